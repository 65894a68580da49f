// An exercise sheet as a small document (headings, paragraphs with inline math, display
// equations, tables, figures), written out as Markdown (GitHub's $...$ and
// $$...$$ math) or as a LaTeX file that compiles with pdflatex and the standard packages
// (amsmath, graphicx, geometry; a .pdf figure at its own size, any other image the line's width).
// Math is LaTeX in both; only the text around it is escaped.
#pragma once

#include <string>
#include <vector>

namespace impulse {

// A run of text, or of inline math (LaTeX, without the $ delimiters).
struct SheetSpan {
    std::string text;
    bool math = false;
};
using SheetLine = std::vector<SheetSpan>;

// Builds a line piece by piece: line().t("speed ").m("v_1").t(" m/s").
struct LineBuilder {
    SheetLine spans;
    LineBuilder& t(const std::string& text) { return spans.push_back({text, false}), *this; }
    LineBuilder& m(const std::string& latex) { return spans.push_back({latex, true}), *this; }
    operator SheetLine() const { return spans; }
};
inline LineBuilder line() { return {}; }

struct SheetBlock {
    enum class Kind { Heading, Paragraph, Equation, Table, Figure };
    Kind kind = Kind::Paragraph;
    int level = 2;                             // Heading: 2 = section, 3 = subsection, 4 = paragraph
    SheetLine text;                            // Heading, Paragraph, Figure (its caption)
    std::string latex;                         // Equation: display math (may hold aligned)
    std::vector<SheetLine> header;             // Table
    std::vector<std::vector<SheetLine>> rows;  // Table
    std::string file;                          // Figure: the image, relative to the sheet
    // The record (index into the result's collisions) this block works out, or kNoRecord: a
    // block of no instant (the question, the data, the inverse question's search, the summary).
    static constexpr int kNoRecord = -1;
    int record = kNoRecord;
};

struct SheetDocument {
    std::string title;
    std::vector<SheetBlock> blocks;
    // Stamped on every block added: the writer sets it while it works out one record.
    int currentRecord = SheetBlock::kNoRecord;

    void heading(const std::string& text, int level = 2);
    void paragraph(const SheetLine& text);
    void equation(const std::string& latex);
    void table(const std::vector<SheetLine>& header, const std::vector<std::vector<SheetLine>>& rows);
    void figure(const std::string& file, const SheetLine& caption);
};

std::string markdownSheet(const SheetDocument& doc);
// fragment: the body only (no preamble, no \documentclass, no \begin{document}), for a course's
// own sheet to \input; that document loads amsmath and graphicx.
std::string latexSheet(const SheetDocument& doc, bool fragment = false);

}  // namespace impulse
