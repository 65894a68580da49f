#include "bundled_lessons.hpp"

#include "lesson_error.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace impulse {
namespace fs = std::filesystem;

namespace {
fs::path executableDir(const std::string& argv0) {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) return self.parent_path();
    return fs::absolute(fs::path(argv0), ec).parent_path();
}
}  // namespace

std::string bundledLessonsDir(const std::string& argv0) {
    if (const char* env = std::getenv("IMPULSE_LESSONS_DIR"); env && *env) return env;
    const fs::path exe = executableDir(argv0);
    for (const fs::path& candidate : {exe / "../share/impulse/lessons", exe / "../lessons"}) {
        std::error_code ec;
        if (fs::is_directory(candidate, ec)) return fs::weakly_canonical(candidate, ec).string();
    }
    return IMPULSE_SOURCE_LESSONS_DIR;
}

std::vector<std::string> bundledLessons(const std::string& argv0) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(bundledLessonsDir(argv0), ec))
        if (entry.is_regular_file() && entry.path().extension() == ".toml") out.push_back(entry.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::string resolveLessonArgument(const std::string& arg, const std::string& argv0) {
    std::error_code ec;
    if (fs::exists(arg, ec) || arg.find('/') != std::string::npos) return arg;
    std::vector<std::string> matches;
    for (const auto& path : bundledLessons(argv0)) {
        const std::string name = fs::path(path).filename().string();
        if (name == arg + ".toml") return path;  // a whole name wins over longer ones it starts
        if (name.rfind(arg, 0) == 0) matches.push_back(path);
    }
    if (matches.size() > 1) {
        std::string msg = "no such file, and it names more than one bundled lesson:";
        for (const auto& m : matches) msg.append(" ").append(fs::path(m).filename().string());
        throw LessonError(arg, {}, "", msg.append(" (give more of the name)"));
    }
    return matches.size() == 1 ? matches.front() : arg;
}

}  // namespace impulse
