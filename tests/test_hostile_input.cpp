// The lesson loader against hostile input (issue 6), in process: what the pre-scan before
// toml++ (toml_prescan.hpp) must still accept, and integers beyond 2^53. The rejected files
// themselves are in tests/data/bad and checked through the CLI (test_cli.cpp).
#include <doctest/doctest.h>

#include <string>

#include "lesson/lesson.hpp"

using namespace impulse;

namespace {
// Two touching balls; `extra` goes after the title, `name1` is ball 1's name as TOML text.
std::string lessonWith(const std::string& extra, const std::string& name1 = "\"ball 1\"") {
    return "title = \"t\"\n" + extra +
           "\n[[body]]\nname = " + name1 + "\nshape = \"circle\"\nradius = 1.0\nmass = 1.0\nposition = [0.0, 0.0]\n"
           "velocity = [1.0, 0.0]\n[[body]]\nname = \"ball 2\"\nshape = \"circle\"\nradius = 1.0\nmass = 1.0\n"
           "position = [2.0, 0.0]\n";
}
}  // namespace

TEST_CASE("hostile input: text other than ASCII stays allowed in strings, quoted keys and comments") {
    // Greek, Cyrillic, CJK and U+FEEF (the fuzzer's character) where TOML allows them: inside
    // one-line, literal and multi-line strings and in comments; a leading byte order mark too.
    const std::string names[] = {"\"ball \xCE\xB1\"", "'\xD0\xB6 literal'", "\"\"\"\xE3\x80\x81 multi\nline\"\"\"",
                                 "'''\xEF\xBB\xAF'''", "\"escaped \\\" \xC3\xA9\""};
    for (const std::string& name : names) {
        CAPTURE(name);
        const Lesson l = parseLesson(lessonWith("# \xCE\xB2 comment \xEF\xBB\xAF", name), "ok.toml");
        CHECK(l.bodies.size() == 2);
    }
    CHECK(parseLesson("\xEF\xBB\xBF" + lessonWith(""), "bom.toml").bodies.size() == 2);
    // A quoted key with non-ASCII in a dotted key is valid TOML (here an unknown key, reported as such).
    try {
        (void)parseLesson(lessonWith("render.\"\xCE\xB1\" = 1"), "key.toml");
        FAIL("accepted an unknown key");
    } catch (const LessonError& e) {
        CHECK(e.message().find("unknown key") != std::string::npos);
    }
}

TEST_CASE("hostile input: a non-ASCII character outside quotes is located, and so is one glued to a value") {
    struct Case {
        std::string extra;
        int line, column;
    };
    // lessonWith puts `extra` on line 2.
    const Case cases[] = {{"question = \"q\" \xC3\xA9", 2, 16}, {"duration = 2\xC3\xA9", 2, 13}, {"\xCE\xB1 = 1", 2, 1},
                          {"duration = 2\"x\"\xC3\xA9", 2, 16}};
    for (const Case& k : cases) {
        CAPTURE(k.extra);
        try {
            (void)parseLesson(lessonWith(k.extra), "bad.toml");
            FAIL("accepted");
        } catch (const LessonError& e) {
            CHECK(e.where().line == k.line);
            CHECK(e.where().column == k.column);
            CHECK(e.message().rfind("TOML syntax: ", 0) == 0);
        }
    }
}

TEST_CASE("hostile input: integers beyond 2^53 are read as the nearest double") {
    // 2^53 + 1 = 9007199254740993 lies halfway between the doubles 2^53 and 2^53 + 2; round to
    // even gives 2^53. (toml++'s value<double>() is empty for it: that once read garbage.)
    const Lesson l = parseLesson(lessonWith("duration = 9007199254740993"), "big.toml");
    REQUIRE(l.settings.duration);
    CHECK(*l.settings.duration == 9007199254740992.0);
}
