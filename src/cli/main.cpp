// pcmdm: text streams to long, coherent 3D human motion (PCMDM, ACM MM 2023).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#include "cli/command.h"
#include "util/error.h"
#include "util/heap_policy.h"

namespace pcmdm::cli {

static std::vector<std::pair<int, CommandSetup>>& registry() {
  static std::vector<std::pair<int, CommandSetup>> r;
  return r;
}
bool register_command(CommandSetup setup, int order) {
  registry().emplace_back(order, setup);
  return true;
}
void setup_all_commands(CLI::App& app) {
  auto r = registry();
  std::stable_sort(r.begin(), r.end(), [](auto& a, auto& b) { return a.first < b.first; });
  for (auto& [order, setup] : r) setup(app);
}

}  // namespace pcmdm::cli

int main(int argc, char** argv) {
  CLI::App app{"pcmdm: turn a stream of text prompts into one long, coherent 3D human motion"};
  app.require_subcommand(1);
  // 1.7x faster CPU forwards (util/heap_policy.h); PCMDM_GLIBC_HEAP=1 keeps glibc's defaults, for
  // A/B measurements or where the resident size must shrink after a large request.
  if (!std::getenv("PCMDM_GLIBC_HEAP")) pcmdm::keep_freed_heap_memory();
  pcmdm::cli::setup_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message
    return 2;     // a bad flag is bad input

  } catch (const pcmdm::Error& e) {
    std::fprintf(stderr, "pcmdm: error: %s\n", e.what());
    return e.kind() == pcmdm::ErrorKind::BadInput ? 2 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcmdm: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
