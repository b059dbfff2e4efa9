// Model::main: the command line of every generator gen_NAME (--out-dir DIR, --description-file PATH).
// Reports description errors (all of them, with file and line; the description's own lines under the
// path given by --description-file) and exits 1 without writing anything; otherwise derives, prints a
// one-line summary, and writes DIR/NAME.hpp and DIR/NAME.cpp through a staged OutputDir.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#ifdef __linux__
#include <sys/personality.h>
#include <unistd.h>
#endif

#include "roadvib/codegen/derive.hpp"
#include "roadvib/codegen/emit.hpp"
#include "roadvib/codegen/model.hpp"
#include "roadvib/common/error.hpp"
#include "roadvib/common/output_dir.hpp"

#if defined(__SANITIZE_ADDRESS__)
// CLN (GiNaC's number library) leaks one small allocation in its static initialisation; without this
// suppression every gen_NAME fails under the address-sanitizer build (preset asan) before its tests run.
extern "C" __attribute__((visibility("default"), used)) const char* __lsan_default_suppressions() {
  return "leak:libcln.so\n";
}
#endif

namespace roadvib::codegen {

namespace {

// GiNaC 1.8 seeds the hash of every expression class with the address of its type name (its hash_seed.h),
// so under address-space layout randomisation the term order of sums and products changes from run to run,
// and with it, in large expressions (3D bodies with full inertia tensors), the shape that GiNaC's automatic
// simplification leaves after differentiation; the printer's canonical operand order cannot undo a different
// shape. The generator therefore runs itself again without the randomisation (the Linux personality
// ADDR_NO_RANDOMIZE, what `setarch -R` sets): the same generator then writes the same bytes. Only the process
// that is this model's generator gen_NAME does so (not a test calling main()); where the kernel refuses the
// personality (some container sandboxes) it goes on as it is.
void rerun_without_address_randomisation([[maybe_unused]] const std::string& exe_name, [[maybe_unused]] char** argv) {
#ifdef __linux__
  const int current = personality(0xffffffff);
  if (current == -1 || (current & ADDR_NO_RANDOMIZE)) return;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || self.filename() != exe_name) return;
  if (personality(static_cast<unsigned long>(current | ADDR_NO_RANDOMIZE)) == -1) return;
  execv(self.c_str(), argv);
  personality(static_cast<unsigned long>(current));  // exec failed: go on as before
#endif
}

}  // namespace

int Model::main(int argc, char** argv) {
  const std::string prog = "gen_" + d_->name;
  rerun_without_address_randomisation(prog, argv);
  CLI::App app{"roadvib code generator for the vehicle model " + d_->name + ": " + d_->description, prog};
  std::string out_dir, description_file;
  app.add_option("--out-dir", out_dir, "directory that receives " + d_->name + ".hpp and " + d_->name + ".cpp")
      ->required();
  app.add_option("--description-file", description_file,
                 "the description's path, named in error messages; its file name must be " + d_->name + ".cpp");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const std::string item = "model '" + d_->name + "'";
  if (!description_file.empty()) {
    // The build names each model after its file (models/NAME.cpp: gen_NAME, roadvib_model_NAME, NAME.hpp).
    const std::string stem = std::filesystem::path(description_file).stem().string();
    if (stem != d_->name)
      error_at(item,
               "the description file is " + std::filesystem::path(description_file).filename().string() +
                   ": the model's name must be its file name, '" + stem + "' (rename the model or the file)",
               d_->file, d_->line);
  }
  if (d_->n_free() == 0) error_at(item, "has no free coordinate", d_->file, d_->line);
  if (d_->bodies.empty()) error_at(item, "has no body", d_->file, d_->line);
  if (!d_->errors.empty()) {
    // The compiler's spelling of the description file (relative under ccache's base_dir, for instance)
    // is replaced by the real path the build gave.
    for (const auto& e : d_->error_items) {
      const std::string& file = !description_file.empty() && e.file == d_->file ? description_file : e.file;
      std::cerr << prog << ": error: " << InputError(e.item, e.message, file, e.line).what() << "\n";
    }
    std::cerr << prog << ": " << d_->errors.size() << " description error(s); nothing written\n";
    return 1;
  }
  try {
    const Derived der = derive(*d_);
    const GeneratedCode code = emit(*d_, der);
    OutputDir out(out_dir, OutputDir::Mode::shared);  // other generators write there too
    for (const auto& [name, text] : {std::pair{d_->name + ".hpp", &code.header}, std::pair{d_->name + ".cpp", &code.source}}) {
      std::ofstream f(out.file(name), std::ios::binary);
      f << *text;
      if (!f) throw InputError("--out-dir", "cannot write " + name);
    }
    out.commit();
    std::cout << prog << ": " << d_->n_free() << " free + " << d_->n_imposed() << " imposed coordinates, "
              << d_->bodies.size() << " bodies, " << d_->points.size() << " points, " << d_->forces.size()
              << " force elements; " << code.operations << " operations after CSE; wrote "
              << out.final_path(d_->name + ".hpp").string() << " and .cpp\n";
  } catch (const std::exception& e) {
    std::cerr << prog << ": error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace roadvib::codegen
