#include "cli/run_command.h"

#include <cstdio>
#include <exception>
#include <string>

#include "core/common/error.h"

namespace skyrender {

int run_command(std::string_view command, const std::function<int()>& work) {
  const std::string prefix = "skyrender " + std::string(command) + ": ";
  try {
    return work();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s%s\n", prefix.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {  // RunError and anything unexpected while running
    std::fprintf(stderr, "%s%s\n", prefix.c_str(), e.what());
    return 3;
  }
}

}  // namespace skyrender
