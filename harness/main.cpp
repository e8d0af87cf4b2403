// umvr: the command line of the suite. Every error a user can cause ends here as one line on
// stderr and exit status 2; running out of memory and internal failures exit 3. `umvr diff`
// and `umvr matrix` also use 1 for "ran, but found differences / failed cells".
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <system_error>

#include "../algorithms/common/diagnostics.h"
#include "../algorithms/common/error.h"
#include "commands.h"
#include "json_report.h"

namespace {

bool isOutOfMemory(const std::system_error& e) {
  // std::thread reports a thread it cannot map a stack for as EAGAIN.
  return e.code() == std::errc::not_enough_memory || e.code() == std::errc::resource_unavailable_try_again;
}

// One line for an exception, the same in main and in a thread that let one escape.
int reportException(std::exception_ptr p) {
  try {
    std::rethrow_exception(p);
  } catch (const umvr::InputError& e) {
    std::cerr << "umvr: " << umvr::printableText(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "umvr: out of memory\n";
    return 3;
  } catch (const std::system_error& e) {
    if (isOutOfMemory(e)) std::cerr << "umvr: out of memory (" << e.what() << ")\n";
    else std::cerr << "umvr: internal error: " << umvr::printableText(e.what()) << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "umvr: internal error: " << umvr::printableText(e.what()) << "\n";
    return 3;
  } catch (...) {
    std::cerr << "umvr: internal error: unknown exception\n";
    return 3;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // An exception escaping a render thread ends the process with the same one line.
  std::set_terminate([] {
    const std::exception_ptr p = std::current_exception();
    if (p) std::_Exit(reportException(p));
    std::cerr << "umvr: internal error: terminate without an exception\n";
    std::_Exit(3);
  });
  CLI::App app{"umvr: volume rendering of unstructured meshes, a comparative benchmark suite"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", std::string("umvr ") + umvr::gitSha());
  umvr::CommandList commands;
  for (umvr::AddCommand add : umvr::registeredCommands()) add(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that exit 0; real parse errors get one line.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "umvr: " << umvr::printableText(e.what()) << " (umvr --help lists the commands and options)\n";
    return 2;
  }
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
    // No command: the help, and a failure status, so that a script missing its command stops.
    std::cerr << app.help() << "umvr: no command given\n";
    return 2;
  } catch (...) {
    return reportException(std::current_exception());
  }
}
