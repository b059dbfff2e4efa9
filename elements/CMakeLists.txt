# Finite element kernels of the ground step, generated from elements/kernels.cpp (cmake/RoadvibElementKernels.cmake).
roadvib_add_element_kernels(kernels SHAPES tet4 tet10 wedge6 wedge15 hex8 tri3 tri6 quad4 quad8 tet15 tri7 wedge21)
