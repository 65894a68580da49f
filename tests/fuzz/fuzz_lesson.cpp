// libFuzzer target for the lesson loader: any bytes in, either a checked lesson (then solved)
// or a LessonError out. A crash, a sanitizer report, a hang or any other exception is a bug:
// a teacher's typo must never take impulse down. Built only with -DIMPULSE_FUZZ=ON and clang
// (scripts/fuzz.sh); seeds are the bundled lessons and tests/data/bad.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lesson/lesson.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        impulse::Lesson lesson = impulse::parseLesson(text, "fuzz.toml");
        // A lesson that bounces for ever is reported after maxEvents events; fewer keep the
        // fuzzer fast without skipping that path.
        lesson.settings.maxEvents = 2000;
        (void)impulse::solveLesson(lesson);
    } catch (const impulse::LessonError&) {
        // The expected outcome for bad input: a located message.
    }
    return 0;
}
