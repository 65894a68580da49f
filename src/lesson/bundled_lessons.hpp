// The lessons shipped with impulse, and how a command-line argument names one.
#pragma once

#include <string>
#include <vector>

namespace impulse {

// The folder of bundled lessons: $IMPULSE_LESSONS_DIR, else next to the executable
// (../share/impulse/lessons or ../lessons), else the source tree it was built from.
std::string bundledLessonsDir(const std::string& argv0);

// Sorted paths of the bundled *.toml lessons.
std::vector<std::string> bundledLessons(const std::string& argv0);

// `arg` itself when it is an existing file; otherwise the bundled lesson named `arg`.toml, or
// else the one whose file name starts with `arg` (so "7.1" finds lessons/7.1-oblique-balls.toml,
// and "head-on-elastic" head-on-elastic.toml, not head-on-elastic-equal.toml); otherwise `arg`
// unchanged, so the loader reports the missing file. Throws LessonError when `arg` is the start
// of several bundled lessons' names, listing them.
std::string resolveLessonArgument(const std::string& arg, const std::string& argv0);

}  // namespace impulse
