#include "sheet_document.hpp"

#include <map>

namespace impulse {

void SheetDocument::heading(const std::string& text, int level) {
    SheetBlock b;
    b.kind = SheetBlock::Kind::Heading;
    b.level = level;
    b.text = line().t(text);
    b.record = currentRecord;
    blocks.push_back(b);
}

void SheetDocument::paragraph(const SheetLine& text) {
    SheetBlock b;
    b.kind = SheetBlock::Kind::Paragraph;
    b.text = text;
    b.record = currentRecord;
    blocks.push_back(b);
}

void SheetDocument::equation(const std::string& latex) {
    SheetBlock b;
    b.kind = SheetBlock::Kind::Equation;
    b.latex = latex;
    b.record = currentRecord;
    blocks.push_back(b);
}

void SheetDocument::table(const std::vector<SheetLine>& header, const std::vector<std::vector<SheetLine>>& rows) {
    SheetBlock b;
    b.kind = SheetBlock::Kind::Table;
    b.header = header;
    b.rows = rows;
    b.record = currentRecord;
    blocks.push_back(b);
}

void SheetDocument::figure(const std::string& file, const SheetLine& caption) {
    SheetBlock b;
    b.kind = SheetBlock::Kind::Figure;
    b.file = file;
    b.text = caption;
    b.record = currentRecord;
    blocks.push_back(b);
}

namespace {

// ----------------------------------------------------------------------------- Markdown

// Characters Markdown would read as markup (emphasis, links, tables, math) in plain text.
std::string markdownText(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (std::string("\\`*_[]<>|$").find(c) != std::string::npos) out += '\\';
        out += c;
    }
    return out;
}

std::string markdownLine(const SheetLine& spans) {
    std::string out;
    for (const SheetSpan& s : spans) out += s.math ? "$" + s.text + "$" : markdownText(s.text);
    return out;
}

// A caption as an image's alternative text: math kept as its letters, LaTeX spacing as spaces.
std::string plain(const SheetLine& spans) {
    std::string out;
    for (const SheetSpan& s : spans) {
        if (!s.math)
            out += s.text;
        else
            for (size_t i = 0; i < s.text.size(); ++i) {
                if (s.text[i] == '\\' && i + 1 < s.text.size() && s.text[i + 1] == ',')
                    out += ' ', ++i;
                else if (s.text[i] != '\\' && s.text[i] != '{' && s.text[i] != '}')
                    out += s.text[i];
            }
    }
    return out;
}

// ----------------------------------------------------------------------------- LaTeX

// One UTF-8 character starting at s[i] (advancing i): its code point, or U+FFFD.
char32_t nextCodePoint(const std::string& s, size_t& i) {
    const unsigned char c = s[i];
    const int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + n >= s.size() + (n == 0 ? 1 : 0)) return ++i, 0xFFFD;
    char32_t cp = n == 0 ? c : (c & (0x3F >> n));
    for (int k = 1; k <= n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    i += size_t(n) + 1;
    return cp;
}

// Plain text for pdflatex: its special characters escaped, the symbols a physics lesson uses
// spelled as LaTeX commands (pdflatex reads Latin-1 letters through inputenc, not Greek).
std::string latexText(const std::string& s) {
    static const std::map<char32_t, std::string> symbols = {{U'\\', "\\textbackslash{}"},
                                                            {U'{', "\\{"},
                                                            {U'}', "\\}"},
                                                            {U'$', "\\$"},
                                                            {U'&', "\\&"},
                                                            {U'%', "\\%"},
                                                            {U'#', "\\#"},
                                                            {U'_', "\\_"},
                                                            {U'~', "\\textasciitilde{}"},
                                                            {U'^', "\\textasciicircum{}"},
                                                            {U'<', "\\textless{}"},
                                                            {U'>', "\\textgreater{}"},
                                                            {U'°', "\\textdegree{}"},
                                                            {U'×', "\\texttimes{}"},
                                                            {U'±', "\\textpm{}"},
                                                            {U'·', "\\textperiodcentered{}"},
                                                            {U'²', "\\textsuperscript{2}"},
                                                            {U'³', "\\textsuperscript{3}"},
                                                            {U'½', "\\textonehalf{}"},
                                                            {U'−', "-"},
                                                            {U'→', "$\\rightarrow$"},
                                                            {U'μ', "$\\mu$"},
                                                            {U'ω', "$\\omega$"},
                                                            {U'θ', "$\\theta$"},
                                                            {U'π', "$\\pi$"},
                                                            {U'Δ', "$\\Delta$"},
                                                            {U'α', "$\\alpha$"},
                                                            {U'β', "$\\beta$"},
                                                            {U'λ', "$\\lambda$"},
                                                            {U'φ', "$\\varphi$"}};
    std::string out;
    for (size_t i = 0; i < s.size();) {
        const size_t start = i;
        const char32_t cp = nextCodePoint(s, i);
        if (auto it = symbols.find(cp); it != symbols.end())
            out += it->second;
        else if (cp < 0x80 || (cp >= 0xC0 && cp <= 0xFF))
            out += s.substr(start, i - start);  // inputenc knows these
        else
            out += "?";
    }
    return out;
}

std::string latexLine(const SheetLine& spans) {
    std::string out;
    for (const SheetSpan& s : spans) out += s.math ? "$" + s.text + "$" : latexText(s.text);
    return out;
}

}  // namespace

std::string markdownSheet(const SheetDocument& doc) {
    std::string out = "# " + markdownText(doc.title) + "\n";
    for (const SheetBlock& b : doc.blocks) {
        out += "\n";
        switch (b.kind) {
            case SheetBlock::Kind::Heading:
                out += std::string(size_t(b.level), '#') + " " + markdownLine(b.text) + "\n";
                break;
            case SheetBlock::Kind::Paragraph:
                out += markdownLine(b.text) + "\n";
                break;
            case SheetBlock::Kind::Equation:
                out += "$$\n" + b.latex + "\n$$\n";
                break;
            case SheetBlock::Kind::Table: {
                const auto row = [](const std::vector<SheetLine>& cells) {
                    std::string r = "|";
                    // Appended piece by piece: GCC 12's false -Wrestrict on operator+ chains (PR 105329).
                    for (const auto& c : cells) r.append(" ").append(markdownLine(c)).append(" |");
                    return r + "\n";
                };
                out += row(b.header) + "|";
                for (size_t k = 0; k < b.header.size(); ++k) out += "---|";
                out += "\n";
                for (const auto& r : b.rows) out += row(r);
                break;
            }
            case SheetBlock::Kind::Figure:
                out += "![" + markdownText(plain(b.text)) + "](" + b.file + ")\n\n*" + markdownLine(b.text) + "*\n";
                break;
        }
    }
    return out;
}

namespace {

// impulse's own vector figures are PDF pages sized for the page; other images fill the line.
bool sizedForPage(const std::string& file) { return file.size() > 4 && file.compare(file.size() - 4, 4, ".pdf") == 0; }

}  // namespace

std::string latexSheet(const SheetDocument& doc, bool fragment) {
    std::string out =
        fragment ? "% Written by impulse (impulse sheet --fragment): \\input this into a document that loads\n"
                   "% amsmath and graphicx.\n"
                 : "% Written by impulse (impulse sheet). Compiles with pdflatex and the standard packages.\n"
        "\\documentclass[11pt,a4paper]{article}\n"
        "\\usepackage[utf8]{inputenc}\n"
        "\\usepackage{amsmath}\n"
        "\\usepackage{graphicx}\n"
        "\\usepackage[margin=2.2cm]{geometry}\n"
        "\\setlength{\\parindent}{0pt}\n"
        "\\setlength{\\parskip}{0.6em}\n"
        "\\begin{document}\n";
    out += "\\section*{" + latexText(doc.title) + "}\n";
    for (const SheetBlock& b : doc.blocks) {
        out += "\n";
        switch (b.kind) {
            case SheetBlock::Kind::Heading:
                out += std::string(b.level <= 2 ? "\\subsection*{" : b.level == 3 ? "\\subsubsection*{" : "\\paragraph*{") +
                       latexLine(b.text) + "}\n";
                break;
            case SheetBlock::Kind::Paragraph:
                out += latexLine(b.text) + "\n";
                break;
            case SheetBlock::Kind::Equation:
                out += "\\[\n" + b.latex + "\n\\]\n";
                break;
            case SheetBlock::Kind::Table: {
                const auto row = [](const std::vector<SheetLine>& cells) {
                    std::string r;
                    for (size_t k = 0; k < cells.size(); ++k) r += (k ? " & " : "") + latexLine(cells[k]);
                    return r + " \\\\\n";
                };
                // Small type and narrow gaps: a lesson's data table has up to eight columns.
                out += "\\begin{center}\n\\small\\setlength{\\tabcolsep}{4pt}\n\\begin{tabular}{" +
                       std::string(b.header.size(), 'l') + "}\n\\hline\n" + row(b.header) + "\\hline\n";
                for (const auto& r : b.rows) out += row(r);
                out += "\\hline\n\\end{tabular}\n\\end{center}\n";
                break;
            }
            case SheetBlock::Kind::Figure:
                out += "\\begin{figure}[h]\n\\centering\n\\includegraphics" +
                       std::string(sizedForPage(b.file) ? "" : "[width=\\linewidth]") + "{" + b.file + "}" +
                       "\n\n\\smallskip{\\small " + latexLine(b.text) + "}\n\\end{figure}\n";
                break;
        }
    }
    return fragment ? out : out + "\n\\end{document}\n";
}

}  // namespace impulse
