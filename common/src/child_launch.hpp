// Starting a child process (private to duloc_process): fork, then in the child only
// async-signal-safe calls until execve() or the body; a failure before that reaches the parent
// through a close-on-exec pipe, so the constructor can throw naming the program.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "duloc/common/child_process.hpp"

namespace duloc::process::detail {

/// Starts `argv` (or, when `body` is set, runs it in the forked copy) as `options` say; returns
/// the pid. Throws std::runtime_error naming `name` and the step that failed.
pid_t launchChild(const std::string& name, const std::vector<std::string>& argv,
                  const std::function<int()>* body, const ChildOptions& options);

}  // namespace duloc::process::detail
