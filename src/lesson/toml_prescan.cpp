#include "toml_prescan.hpp"

#include <cstdio>
#include <string>

namespace impulse {
namespace {

// A tiny TOML tokenizer that knows only where strings and comments begin and end: enough to
// tell "outside quotes" from inside. Anything it misreads in a broken file, toml++ then reports.
class Scanner {
public:
    explicit Scanner(std::string_view text) : s_(text) {
        if (s_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3, column_ = 2;  // the BOM toml++ skips
    }

    std::optional<PrescanProblem> run() {
        while (i_ < s_.size()) {
            const unsigned char c = byte();
            if (expectValue_ && c != ' ' && c != '\t' && c != '\r' && c != '"' && c != '\'' && c != '[' && c != '{' &&
                c != '\n' && c != '#') {
                if (auto p = checkBareValue()) return p;
                expectValue_ = false;
            }
            if (c == '#') skipComment();
            else if (c == '"' || c == '\'') {
                if (auto p = skipString(c)) return p;
                expectValue_ = false;
            } else if (c >= 0x80) return problemHere(nonAscii("outside quotes: text other than ASCII is allowed only inside strings and comments"));
            else if (c == '.') {
                if (++segments_ > kMaxKeySegments)
                    return problemHere("TOML syntax: a key nested more than " + std::to_string(kMaxKeySegments) +
                                       " levels deep (a.b.c... with too many parts)");
                advance();
            } else {
                structure(c);
                advance();
            }
        }
        return std::nullopt;
    }

private:
    unsigned char byte(size_t ahead = 0) const { return i_ + ahead < s_.size() ? (unsigned char)s_[i_ + ahead] : 0; }

    // One byte on; columns count characters (UTF-8 continuation bytes do not start one), as toml++'s do.
    void advance() {
        const unsigned char c = byte();
        ++i_;
        if (c == '\n') ++line_, column_ = 1;
        else if ((c & 0xC0) != 0x80) ++column_;
    }

    PrescanProblem problemHere(const std::string& message) const { return {{line_, column_}, message}; }

    // "'é' (U+00E9) " + what, or "a byte 0xFF that is not UTF-8 " + what.
    std::string nonAscii(const std::string& what) const {
        const unsigned char c = byte();
        const int n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
        unsigned long cp = n == 1 ? c : c & (0x3F >> (n - 1));
        bool valid = n > 1 && c < 0xF8;
        for (int k = 1; k < n && valid; ++k) {
            if ((byte(k) & 0xC0) != 0x80) valid = false;
            cp = (cp << 6) | (byte(k) & 0x3F);
        }
        char buf[64];
        if (valid) {
            std::snprintf(buf, sizeof buf, " (U+%04lX) ", cp);
            return "TOML syntax: '" + std::string(s_.substr(i_, n)) + "'" + buf + what;
        }
        std::snprintf(buf, sizeof buf, "a byte 0x%02X that is not UTF-8 text ", c);
        return "TOML syntax: " + std::string(buf) + what;
    }

    void skipComment() {
        while (i_ < s_.size() && byte() != '\n') advance();
    }

    bool at(std::string_view what) const { return s_.substr(i_, what.size()) == what; }

    // From an opening quote to just past the closing one (or the end of the line of an
    // unterminated one-line string, which toml++ then reports).
    std::optional<PrescanProblem> skipString(unsigned char quote) {
        const std::string triple(3, char(quote));
        const bool multi = at(triple);
        for (int k = 0; k < (multi ? 3 : 1); ++k) advance();
        while (i_ < s_.size()) {
            const unsigned char c = byte();
            if (multi && at(triple)) {
                for (int k = 0; k < 3; ++k) advance();
                // Up to two more quotes belong to the string (""""" ends with two quotes in it).
                for (int k = 0; k < 2 && byte() == quote; ++k) advance();
                return std::nullopt;
            }
            if (!multi && c == quote) {
                advance();
                return std::nullopt;
            }
            if (!multi && c == '\n') return std::nullopt;
            if (c == '\\' && quote == '"') {
                advance();
                if (!multi) {
                    if (i_ < s_.size() && byte() != '\n') advance();
                    continue;
                }
                // In a multi-line basic string toml++ classifies the character after a backslash
                // (and, after a line-ending backslash, each one it skips) as whitespace or not.
                const bool lineEnding = byte() == ' ' || byte() == '\t' || byte() == '\r' || byte() == '\n';
                while (lineEnding && (byte() == ' ' || byte() == '\t' || byte() == '\r' || byte() == '\n')) advance();
                if (byte() >= 0x80)
                    return problemHere(nonAscii(lineEnding ? "right after a line-ending backslash in a \"\"\" string: put an ASCII character before it"
                                                           : "after a backslash: not an escape sequence"));
                if (!lineEnding && i_ < s_.size()) advance();
                continue;
            }
            advance();
        }
        return std::nullopt;
    }

    // Where values start (after '=', and after '[' or ',' inside an array) and where keys do.
    void structure(unsigned char c) {
        // A key starts afresh after any of these (a number's '.' counts once, harmlessly).
        if (c == '\n' || c == '=' || c == '[' || c == ']' || c == ',' || c == '{' || c == '}') segments_ = 1;
        const bool inArray = !nesting_.empty() && nesting_.back() == '[';
        if (c == '=') expectValue_ = true;
        else if (c == '[' && (expectValue_ || !nesting_.empty())) nesting_.push_back('['), expectValue_ = true;
        else if (c == '{' && (expectValue_ || !nesting_.empty())) nesting_.push_back('{'), expectValue_ = false;
        else if ((c == ']' || c == '}') && !nesting_.empty()) nesting_.pop_back(), expectValue_ = false;
        else if (c == ',') expectValue_ = inArray;
        else if (c == '\n' && nesting_.empty()) expectValue_ = false;
    }

    // A bare value (number, boolean, date, inf, nan): toml++ scans ahead from its first character
    // to the next value terminator (whitespace, ']', '}', ',', '#'), quotes included, classifying
    // each as whitespace or not; a non-ASCII one there is the same undefined behaviour (and never
    // part of a valid value). A date followed by a space may go on to a time: scanned on too.
    std::optional<PrescanProblem> checkBadValueAhead(size_t from, int column) const {
        int col = column;
        for (size_t k = from; k < s_.size(); ++k) {
            const unsigned char c = (unsigned char)s_[k];
            if (c == ' ' || c == '\t' || (c >= '\n' && c <= '\r') || c == ']' || c == '}' || c == ',' || c == '#') {
                const std::string_view token = s_.substr(from, k - from);
                const bool date = token.size() == 10 && token[4] == '-' && token[7] == '-';
                if (date && c == ' ') return checkBadValueAhead(k + 1, col + 1);
                return std::nullopt;
            }
            if (c >= 0x80) {
                Scanner at(*this);
                at.i_ = k, at.column_ = col;
                return at.problemHere(at.nonAscii("in a value: numbers, dates, true and false are ASCII"));
            }
            if ((c & 0xC0) != 0x80) ++col;
        }
        return std::nullopt;
    }
    std::optional<PrescanProblem> checkBareValue() const { return checkBadValueAhead(i_, column_); }

    std::string_view s_;
    size_t i_ = 0;
    int line_ = 1, column_ = 1;
    int segments_ = 1;
    bool expectValue_ = false;
    std::string nesting_;  // '[' for each open array, '{' for each open inline table
};

}  // namespace

std::optional<PrescanProblem> prescanToml(std::string_view text) { return Scanner(text).run(); }

}  // namespace impulse
