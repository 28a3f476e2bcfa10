// `omninav vectors --out DIR [--force]`: (re)generate the kernel test vectors
// (host_ref/vectors/vector_set.hpp); --force over an existing set prints every array that changed
// ("changed: kernel/case array (role): ..."). `--check [DIR]` regenerates into a temporary folder
// and compares byte for byte with DIR (default: --out), exit 1 with the first difference named;
// with both --out and --check DIR the fresh set is also written to --out. `--check DIR --on iss`
// instead runs the kernels' C64x+ build (firmware/vector_check for tic6x-elf-gcc) on the
// instruction-set simulator over DIR plus --random N seeded cases per kernel (docs/c64x_iss.md).
#include "c64x_iss/vector_check_on_iss.hpp"
#include "host_ref/cli/command_registry.hpp"
#include "host_ref/common/user_error.hpp"
#include "host_ref/vectors/vector_set.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

namespace omninav::cli {
namespace {

struct VectorsOptions {
  std::string out, check_dir, on = "host";
  unsigned long random = 5000, seed = 12;
  bool check = false;
  bool force = false;
};

void add_vectors(CLI::App& app) {
  auto o = std::make_shared<VectorsOptions>();
  app.add_option("--out", o->out, "vector folder to write (manifest.json + <kernel>/<case>.bin)");
  CLI::Option* check = app.add_option("--check", o->check_dir,
                                      "regenerate in a temporary folder and compare byte for byte with DIR "
                                      "(default: --out)")
                           ->expected(0, 1)
                           ->type_name("[DIR]");
  app.add_flag("--force", o->force, "replace an existing vector set");
  app.add_option("--on", o->on, "where --check runs the kernels: host (regenerate and compare) or iss "
                                "(their C64x+ machine code on the simulator)")
      ->check(CLI::IsMember({"host", "iss"}))
      ->capture_default_str();
  app.add_option("--random", o->random, "with --on iss: seeded random cases per kernel")->capture_default_str();
  app.add_option("--seed", o->seed, "with --on iss: seed of the random cases")->capture_default_str();
  app.callback([o, check] {
    o->check = check->count() > 0;
    if (o->on == "iss") {
      if (!o->check || o->check_dir.empty()) throw UserError("vectors: --on iss needs --check DIR");
      // The status goes up through main (CLI::RuntimeError), not std::exit: main's objects are
      // then destroyed, and LeakSanitizer (./dev asan, use_stacks=0) does not see them as leaks.
      int status = 0;
      try {
        status = c64x::vector_check_on_iss(o->check_dir, o->random, o->seed, std::cout);
      } catch (const std::invalid_argument& e) {
        throw UserError(e.what());
      }
      if (status != 0) throw CLI::RuntimeError(status);
      return;
    }
    if (!o->check && o->out.empty()) throw UserError("vectors: --out DIR is required (or --check DIR)");
    if (o->check && o->check_dir.empty() && o->out.empty()) throw UserError("vectors: --check needs a folder (--check DIR or --out DIR)");
    if (o->check && !o->check_dir.empty() && !o->out.empty()) {  // write a fresh set too
      const auto cases = vectors::generate_vector_set();
      vectors::write_vector_set(cases, o->out, o->force);
    }
    if (o->check) {
      const std::string against = o->check_dir.empty() ? o->out : o->check_dir;
      if (const auto difference = vectors::check_vector_set(against)) {
        std::cerr << "omninav: vectors differ: " << *difference << "\n";
        throw CLI::RuntimeError(1);
      }
      std::cout << "vectors: " << against << " regenerates byte for byte\n";
      return;
    }
    const auto cases = vectors::generate_vector_set();
    std::vector<std::string> changes;
    const bool replacing = o->force && std::filesystem::exists(std::filesystem::path(o->out) / "manifest.json");
    if (replacing) changes = vectors::describe_vector_changes(cases, o->out);
    vectors::write_vector_set(cases, o->out, o->force);
    if (replacing) {  // the generator says what changed against the set it replaced
      for (const std::string& line : changes) std::cout << "changed: " << line << "\n";
      if (changes.empty()) std::cout << "vectors: unchanged\n";
    }
    std::cout << "vectors: " << cases.size() << " cases -> " << o->out << "\n";
  });
}

CommandRegistration registration{"vectors", "Generate the kernel test vectors (inputs, natural-C and float outputs, manifest)", add_vectors};

}  // namespace
}  // namespace omninav::cli
