#include "process_kill.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ov9d::test {

namespace {

namespace fs = std::filesystem;

int decode_status(int status) {
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
    return -1;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

pid_t spawn_ov9d(const std::vector<std::string>& args, const SpawnOptions& options) {
    // Everything the child needs is prepared before fork: between fork and exec the child may
    // only make async-signal-safe calls (the test process can have threads).
    std::vector<std::string> argv_strings;
    argv_strings.push_back(OV9D_CLI);
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : argv_strings) argv.push_back(s.data());
    argv.push_back(nullptr);
    const std::string out = options.out_path.empty() ? "/dev/null" : options.out_path;
    const std::string err = options.err_path.empty() ? "/dev/null" : options.err_path;
    const long long limit = options.file_size_limit;

    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out_fd < 0 || err_fd < 0) ::_exit(126);
        ::dup2(out_fd, STDOUT_FILENO);
        ::dup2(err_fd, STDERR_FILENO);
        ::close(out_fd);
        ::close(err_fd);
        if (limit > 0) {
            struct rlimit rl;
            rl.rlim_cur = rl.rlim_max = rlim_t(limit);
            if (::setrlimit(RLIMIT_FSIZE, &rl) != 0) ::_exit(125);
            // A write past the limit then fails with EFBIG, as on a full disk, instead of
            // killing the process.
            ::signal(SIGXFSZ, SIG_IGN);
        }
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    return pid;
}

int wait_child(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR)
            throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    return decode_status(status);
}

bool child_exited(pid_t pid, int* code) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r < 0) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (r == 0) return false;
    *code = decode_status(status);
    return true;
}

int kill_child(pid_t pid) {
    ::kill(pid, SIGKILL);  // a child that already ended is a zombie until waited for: harmless
    return wait_child(pid);
}

CliResult run_ov9d_argv(const std::vector<std::string>& args, long long file_size_limit) {
    const std::string dir = make_temp_dir("cli_argv");
    SpawnOptions options;
    options.out_path = dir + "/out";
    options.err_path = dir + "/err";
    // The limit would also cut the captured output; it is small, so that does not matter.
    options.file_size_limit = file_size_limit;
    CliResult r;
    r.exit_code = wait_child(spawn_ov9d(args, options));
    r.out = slurp(options.out_path);
    r.err = slurp(options.err_path);
    fs::remove_all(dir);
    return r;
}

}  // namespace ov9d::test
