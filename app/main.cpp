#include <CLI/CLI.hpp>

#include <iostream>

#include "analysis/errors.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "huge_pages.hpp"
#include "keyscope/motion/version.hpp"

int main(int argc, char** argv) {
  // First of all: the restart with huge pages (huge_pages.hpp) replaces this process.
  keyscope::cli::restart_with_huge_pages(argv);
  CLI::App app{"KeyScope: find, inspect and judge key-frames in motion-capture data"};
  app.set_version_flag("--version", keyscope::version());
  app.require_subcommand(0, 1);
  app.footer(
      "Environment: KEYSCOPE_HUGE_PAGES=0 stops keyscope from starting itself again with glibc's "
      "glibc.malloc.hugetlb=1 (transparent huge pages for the heap: fewer page faults on long clips, "
      "the same results; docs/cli.md, \"Environment\").");
  // A bad option prints one line: the command, the option, what it takes and what it was given
  // (cli_errors.hpp). The whole usage is one --help away; printed after every mistake it buries it.
  app.failure_message([](const CLI::App* root, const CLI::Error& error) {
    return keyscope::cli::one_line_failure(*root, error) + "\n";
  });
  keyscope::cli::register_info(app);
  keyscope::cli::register_extract(app);
  keyscope::cli::register_compare(app);
  keyscope::cli::register_table(app);
  keyscope::cli::register_batch(app);
  keyscope::cli::register_reduce(app);
  keyscope::cli::register_export(app);
#ifdef KEYSCOPE_HAS_VIEWER
  keyscope::cli::register_view(app);
  keyscope::cli::register_render(app);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // A bad option prints its line and exits 2 (CLI11's own code for --help is 0).
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  } catch (const keyscope::cli::Exit& exit) {
    return exit.code;
  } catch (const keyscope::analysis::InputError& error) {
    // Bad input the analysis core refused (a file, a weights file, settings): one line, exit 2.
    std::cerr << "error: " << error.what() << '\n';
    return 2;
  } catch (const keyscope::analysis::OutputError& error) {
    std::cerr << "error: " << error.what() << '\n';
    return 1;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
  }
  return 0;
}
