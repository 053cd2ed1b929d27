#pragma once
// The one place where a command's failure becomes its exit code (docs/spec/cli.md, "Exit codes"):
// InputError -> 2 (bad input), RunError or any other exception -> 3 (a failure while running),
// each with one line "skyrender COMMAND: message" on stderr. The command's own result (0, or 1
// for a failed comparison) passes through.
#include <functional>
#include <string_view>

namespace skyrender {

int run_command(std::string_view command, const std::function<int()>& work);

}  // namespace skyrender
