// Element topology tables (element.hpp) and the element-type names and VTK cell types of ground_mesh.hpp.
// Node orders are VTK's.
#include "roadvib/mesh/element.hpp"

#include <stdexcept>

namespace roadvib::mesh {

int nodes_per_element(ElementType t) {
  switch (t) {
    case ElementType::tet4: return 4;
    case ElementType::tet10: return 10;
    case ElementType::wedge6: return 6;
    case ElementType::wedge15: return 15;
    case ElementType::hex8: return 8;
  }
  return 0;
}

const char* element_type_name(ElementType t) {
  switch (t) {
    case ElementType::tet4: return "tet4";
    case ElementType::tet10: return "tet10";
    case ElementType::wedge6: return "wedge6";
    case ElementType::wedge15: return "wedge15";
    case ElementType::hex8: return "hex8";
  }
  return "?";
}

int vtk_cell_type(ElementType t) {
  switch (t) {
    case ElementType::tet4: return 10;     // VTK_TETRA
    case ElementType::tet10: return 24;    // VTK_QUADRATIC_TETRA
    case ElementType::wedge6: return 13;   // VTK_WEDGE
    case ElementType::wedge15: return 26;  // VTK_QUADRATIC_WEDGE
    case ElementType::hex8: return 12;     // VTK_HEXAHEDRON
  }
  return 0;
}

int corner_count(ElementType t) {
  switch (t) {
    case ElementType::tet4:
    case ElementType::tet10: return 4;
    case ElementType::wedge6:
    case ElementType::wedge15: return 6;
    case ElementType::hex8: return 8;
  }
  return 0;
}

const std::vector<LocalFace>& local_faces(ElementType t) {
  // Mid-edge node positions: tet10 edges 01:4 12:5 02:6 03:7 13:8 23:9;
  // wedge15 edges 01:6 12:7 20:8 34:9 45:10 53:11 03:12 14:13 25:14.
  static const std::vector<LocalFace> tet4{{3, {0, 1, 3}}, {3, {1, 2, 3}}, {3, {2, 0, 3}}, {3, {0, 2, 1}}};
  static const std::vector<LocalFace> tet10{{6, {0, 1, 3, 4, 8, 7}}, {6, {1, 2, 3, 5, 9, 8}},
                                            {6, {2, 0, 3, 6, 7, 9}}, {6, {0, 2, 1, 6, 5, 4}}};
  // Wedges in VTK's convention (vtkWedge.h): the right-hand normal of (0,1,2) points away from (3,4,5);
  // faces as vtkWedge's face list.
  static const std::vector<LocalFace> wedge6{
      {3, {0, 1, 2}}, {3, {3, 5, 4}}, {4, {0, 3, 4, 1}}, {4, {1, 4, 5, 2}}, {4, {2, 5, 3, 0}}};
  static const std::vector<LocalFace> wedge15{{6, {0, 1, 2, 6, 7, 8}},
                                              {6, {3, 5, 4, 11, 10, 9}},
                                              {8, {0, 3, 4, 1, 12, 9, 13, 6}},
                                              {8, {1, 4, 5, 2, 13, 10, 14, 7}},
                                              {8, {2, 5, 3, 0, 14, 11, 12, 8}}};
  static const std::vector<LocalFace> hex8{{4, {0, 3, 2, 1}}, {4, {4, 5, 6, 7}}, {4, {0, 1, 5, 4}},
                                           {4, {1, 2, 6, 5}}, {4, {2, 3, 7, 6}}, {4, {3, 0, 4, 7}}};
  switch (t) {
    case ElementType::tet4: return tet4;
    case ElementType::tet10: return tet10;
    case ElementType::wedge6: return wedge6;
    case ElementType::wedge15: return wedge15;
    case ElementType::hex8: return hex8;
  }
  throw std::logic_error("local_faces: unknown element type");
}

const std::vector<std::array<int, 2>>& local_edges(ElementType t) {
  static const std::vector<std::array<int, 2>> tet{{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};
  static const std::vector<std::array<int, 2>> wedge{{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5},
                                                     {5, 3}, {0, 3}, {1, 4}, {2, 5}};
  static const std::vector<std::array<int, 2>> hex{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                                   {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  switch (t) {
    case ElementType::tet4:
    case ElementType::tet10: return tet;
    case ElementType::wedge6:
    case ElementType::wedge15: return wedge;
    case ElementType::hex8: return hex;
  }
  throw std::logic_error("local_edges: unknown element type");
}

}  // namespace roadvib::mesh
