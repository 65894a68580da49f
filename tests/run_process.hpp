// Runs a program (the impulse binary) in a child process, as a user runs it, with its exit
// code, standard output and standard error captured separately. Shared by the CLI, render and
// reference tests.
#pragma once

#include <doctest/doctest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

extern char** environ;

namespace impulse_tests {

struct RunResult {
    int code = -1;          // exit code; 128 + signal number when killed by a signal
    bool signalled = false; // killed by a signal (a crash, or our timeout)
    bool timedOut = false;
    std::string out, err;
};

struct RunOptions {
    std::optional<std::string> input;  // standard input; /dev/null when absent
    std::string cwd;                   // working directory; unchanged when empty
    // IMPULSE_LESSONS_DIR for the child; unset when absent.
    std::optional<std::string> lessonsDir;
    double timeoutSeconds = 60;
};

// Runs `exe args...` and waits for it. Standard output and standard error are read through
// separate pipes (polled together, so neither can fill up and block the child).
inline RunResult runProcess(const std::string& exe, const std::vector<std::string>& args, const RunOptions& opt) {
    RunResult r;
    int inPipe[2] = {-1, -1}, outPipe[2], errPipe[2];
    REQUIRE(pipe(outPipe) == 0);
    REQUIRE(pipe(errPipe) == 0);
    if (opt.input) REQUIRE(pipe(inPipe) == 0);

    // Environment for the child, prepared before fork.
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "IMPULSE_LESSONS_DIR=", 20) != 0) env.emplace_back(*e);
    if (opt.lessonsDir) env.push_back("IMPULSE_LESSONS_DIR=" + *opt.lessonsDir);
    std::vector<char*> envp;
    for (auto& s : env) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<std::string> argStore = {exe};
    argStore.insert(argStore.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : argStore) argv.push_back(s.data());
    argv.push_back(nullptr);

    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        if (opt.input) {
            dup2(inPipe[0], STDIN_FILENO);
        } else {
            const int devnull = open("/dev/null", O_RDONLY);
            dup2(devnull, STDIN_FILENO);
        }
        dup2(outPipe[1], STDOUT_FILENO);
        dup2(errPipe[1], STDERR_FILENO);
        for (int fd : {inPipe[0], inPipe[1], outPipe[0], outPipe[1], errPipe[0], errPipe[1]})
            if (fd > STDERR_FILENO) close(fd);
        signal(SIGPIPE, SIG_DFL);  // the parent ignores it; an ignored signal survives exec
        if (!opt.cwd.empty() && chdir(opt.cwd.c_str()) != 0) _exit(126);
        execve(exe.c_str(), argv.data(), envp.data());
        _exit(127);
    }
    close(outPipe[1]);
    close(errPipe[1]);

    // Feed standard input (small) and collect both outputs.
    std::string pendingInput = opt.input.value_or("");
    int inFd = -1;
    if (opt.input) {
        close(inPipe[0]);
        inFd = inPipe[1];
        fcntl(inFd, F_SETFL, O_NONBLOCK);
        if (pendingInput.empty()) close(inFd), inFd = -1;
    }
    signal(SIGPIPE, SIG_IGN);  // a child that exits without reading its input must not kill us
    int outFd = outPipe[0], errFd = errPipe[0];
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(opt.timeoutSeconds);
    while (outFd >= 0 || errFd >= 0) {
        std::vector<pollfd> fds;
        if (outFd >= 0) fds.push_back({outFd, POLLIN, 0});
        if (errFd >= 0) fds.push_back({errFd, POLLIN, 0});
        if (inFd >= 0) fds.push_back({inFd, POLLOUT, 0});
        const int left = int(std::chrono::duration_cast<std::chrono::milliseconds>(
                                 deadline - std::chrono::steady_clock::now()).count());
        if (left <= 0) {
            r.timedOut = true;
            kill(pid, SIGKILL);
            break;
        }
        const int n = poll(fds.data(), fds.size(), left);
        if (n < 0 && errno == EINTR) continue;
        for (const pollfd& p : fds) {
            if (!p.revents) continue;
            if (p.fd == inFd) {
                const ssize_t w = write(inFd, pendingInput.data(), pendingInput.size());
                if (w > 0) pendingInput.erase(0, size_t(w));
                if (w < 0 || pendingInput.empty()) close(inFd), inFd = -1;
                continue;
            }
            char buf[4096];
            const ssize_t got = read(p.fd, buf, sizeof buf);
            std::string& sink = p.fd == outFd ? r.out : r.err;
            if (got > 0) sink.append(buf, size_t(got));
            else {
                close(p.fd);
                (p.fd == outFd ? outFd : errFd) = -1;
            }
        }
    }
    for (int fd : {inFd, outFd, errFd})
        if (fd >= 0) close(fd);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
    else if (WIFSIGNALED(status)) r.signalled = true, r.code = 128 + WTERMSIG(status);
    return r;
}

}  // namespace impulse_tests
