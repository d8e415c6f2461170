// cgrasp: command-line front end of the library (CONVENTIONS.md §5).
#include <CLI/CLI.hpp>
#include <iostream>

#include "CliSupport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/version.h"

int main(int argc, char** argv) {
  using namespace cgrasp::cli;
  CLI::App app{"cgrasp: autonomous grasping with continuum robots (Li et al., OctArm)"};
  app.set_version_flag("--version", std::string("cgrasp ") + CGRASP_VERSION_STRING);
  app.require_subcommand(1);
  int result = kSolved;
  for (CommandAdder add : registeredCommands()) add(app, &result);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::cerr << "cgrasp: " << what << " (see cgrasp --help)\n";
    return kBadInput;
  } catch (const cgrasp::InputError& e) {
    std::cerr << "cgrasp: " << e.what() << '\n';
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "cgrasp: internal error: " << e.what() << '\n';
    return 3;
  }
  return result;
}
