// Starts ov9d as a child process directly (fork + execv, no shell), so the test holds ov9d's own
// PID: to SIGKILL it at a chosen moment, or to run it under a resource limit (a "full disk").
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "run_cli.h"

namespace ov9d::test {

struct SpawnOptions {
    std::string out_path;           // the child's stdout goes here ("" = /dev/null)
    std::string err_path;           // the child's stderr goes here ("" = /dev/null)
    long long file_size_limit = 0;  // > 0: RLIMIT_FSIZE in the child (bytes), SIGXFSZ ignored
};

// Runs OV9D_CLI with `args` (argv[1…]) in a child process; returns its PID.
// Throws std::runtime_error if the child cannot be started.
pid_t spawn_ov9d(const std::vector<std::string>& args, const SpawnOptions& options);

// Waits for the child: its exit code, or 128 + the signal that ended it.
int wait_child(pid_t pid);

// Without blocking: true, with the code as wait_child gives it, once the child has ended.
bool child_exited(pid_t pid, int* code);

// SIGKILL, then wait. Returns what wait_child returns: 128 + SIGKILL, or the exit code if the
// child had already finished on its own.
int kill_child(pid_t pid);

// spawn_ov9d + wait_child, capturing stdout and stderr (run_ov9d without the shell).
CliResult run_ov9d_argv(const std::vector<std::string>& args, long long file_size_limit = 0);

}  // namespace ov9d::test
