#include "report_command.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#ifndef DECEL_PYTHON_EXECUTABLE
#define DECEL_PYTHON_EXECUTABLE "python3"
#endif
#ifndef DECEL_PYTHON_DIR
#define DECEL_PYTHON_DIR ""
#endif
#ifndef DECEL_BUILD_DIR
#define DECEL_BUILD_DIR ""
#endif
#ifndef DECEL_PYTHON_FROM_BINDIR
#define DECEL_PYTHON_FROM_BINDIR ""
#endif

namespace decel::app {
namespace {

/// The folder holding the Python package `decel` for this command: the build's python/ folder
/// when the command is the one in the build folder; for an installed command the install's
/// package folder, found from the command's own folder (DECEL_PYTHON_FROM_BINDIR, relative to
/// it or absolute), so that a prefix works wherever it was installed or moved. "" when there
/// is none (the interpreter's own site-packages may still hold the package).
std::string PackageParent() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (ec) return DECEL_PYTHON_DIR;
  const fs::path build = fs::weakly_canonical(DECEL_BUILD_DIR, ec);
  if (!ec && !build.empty() && exe.parent_path() == build) return DECEL_PYTHON_DIR;
  const fs::path rel = DECEL_PYTHON_FROM_BINDIR;
  if (rel.empty()) return "";
  const fs::path dir = rel.is_absolute() ? rel : (exe.parent_path() / rel).lexically_normal();
  return fs::exists(dir / "decel" / "__init__.py", ec) ? dir.string() : std::string();
}

}  // namespace

void AddReportCommand(CLI::App& app, ReportCommand* rc) {
  rc->command = app.add_subcommand(
      "report",
      "Write DIR/report/index.html (figures, requirements, events) for a run or campaign");
  rc->command->add_option("dir", rc->dir, "Run folder (decel run) or campaign folder (decel mc)")
      ->required();
  rc->command->add_option("-o,--output", rc->output, "Report folder (default DIR/report)");
}

int RunReportCommand(const ReportCommand& rc) {
  // The interpreter the package was built for; DECEL_PYTHON overrides it (the command-line tool
  // may read the environment; the library never does).
  std::string python = DECEL_PYTHON_EXECUTABLE;
  if (const char* p = std::getenv("DECEL_PYTHON"); p && *p) python = p;
  std::string path = PackageParent();
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) {
    path = path.empty() ? std::string(old) : path + ":" + old;
  }
  if (!path.empty()) setenv("PYTHONPATH", path.c_str(), 1);

  std::vector<std::string> args = {python, "-m", "decel.report", rc.dir};
  if (!rc.output.empty()) {
    args.push_back("--output");
    args.push_back(rc.output);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  execvp(argv[0], argv.data());
  std::cerr << "decel: cannot start " << python << " for the report: " << std::strerror(errno)
            << "\n";
  return 2;
}

}  // namespace decel::app
