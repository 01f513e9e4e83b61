#pragma once
// Runs the built roadfuse binary for end-to-end tests and captures its output and exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace roadfuse::test {

struct CliResult {
    int exit_code;
    std::string out;
    std::string err;
};

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Runs `roadfuse ARGS` (ARGS already shell-quoted) with stdout and stderr captured.
inline CliResult run_cli(const std::string& args) {
    namespace fs = std::filesystem;
    static int counter = 0;
    const fs::path dir = fs::temp_directory_path() / ("roadfuse-cli-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path out = dir / ("out" + std::to_string(counter));
    const fs::path err = dir / ("err" + std::to_string(counter++));
    const std::string cmd = std::string(ROADFUSE_BINARY) + " " + args + " >" + out.string() +
                            " 2>" + err.string() + " </dev/null";
    const int status = std::system(cmd.c_str());
    CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : 128, read_text(out), read_text(err)};
    fs::remove(out);
    fs::remove(err);
    return r;
}

}  // namespace roadfuse::test
