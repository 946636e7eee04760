#pragma once
// The reports' document model (docs/report.md): a section is a titled list of labelled
// quantities and free lines, built once from a Prediction and rendered as report.txt's
// 1965 layout and as report.html from the same rows. Private to the report layer; the
// text renderer is in the engine (report_document.cpp), the HTML one in the plots
// library (report_document_html.cpp).

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shipman::report {

/// The unit a quantity is shown in: the printed number is value / si.
struct QuantityUnit {
  double si = 1.0;   ///< base units per shown unit (0.3048 m per ft; 1 for a pure number)
  std::string text;  ///< as report.txt prints it ("FT", "DEG/SEC", "KNOTS (25.3 FT/SEC, FN 0.263)")
  std::string html;  ///< as report.html writes it ("ft", "deg/s", "kn")
};

/// Which outputs show a row or a line.
enum class Target { Both, Text, Html };

/// A labelled quantity: one row of a section, in both outputs.
struct Quantity {
  Quantity(std::string text, std::string html, std::optional<double> v, QuantityUnit u, int digits = 2,
           std::optional<int> html_digits = std::nullopt)
      : text_label(std::move(text)),
        html_label(std::move(html)),
        value(v),
        unit(std::move(u)),
        decimals(digits),
        html_decimals(html_digits) {}
  std::string text_label;       ///< report.txt's label, in its capitals ("RUDDER RATE")
  std::string html_label;       ///< report.html's label ("rudder rate")
  std::optional<double> value;  ///< in the base unit of `unit.si` (SI, except rpm); absent: "-" / "–"
  QuantityUnit unit;
  int decimals = 2;                  ///< printed decimals (report.txt, and report.html unless below)
  std::optional<int> html_decimals;  ///< report.html's decimals when they differ
  Target target = Target::Both;

  int decimals_in_html() const { return html_decimals.value_or(decimals); }
  bool in_text() const { return target != Target::Html; }
  bool in_html() const { return target != Target::Text; }
};

/// A free line: report.txt's text line and/or report.html's markup (absent: not shown there).
struct Line {
  std::optional<std::string> text;  ///< one line of report.txt ("" is a blank line)
  std::optional<std::string> html;  ///< HTML, written as given (escaped by its builder)
};
inline Line text_line(std::string s) { return Line{std::move(s), std::nullopt}; }
inline Line html_line(std::string s) { return Line{std::nullopt, std::move(s)}; }

/// A section: lines before the quantities, the quantities, lines after them.
struct Section {
  Section(std::string section_id, std::string html_heading, std::string contents_entry)
      : id(std::move(section_id)), html_title(std::move(html_heading)), text_contents(std::move(contents_entry)) {}
  std::string id;             ///< report.html's section id and contents anchor ("ship")
  std::string html_title;     ///< its heading ("Ship data")
  std::string text_contents;  ///< report.txt's contents entry
  std::vector<Line> intro;
  std::vector<Quantity> quantities;
  std::string caption;  ///< report.html's caption of the quantities' table ("" = none)
  std::vector<Line> notes;
};

/// `name` with a space and dots to `width` ("DRAFT D ......").
std::string dotted(const std::string& name, std::size_t width = 46);

/// One quantity as report.txt prints it: "  LABEL ...... =     12.34  UNIT".
std::string text_row(const Quantity& q);

/// The section as report.txt's lines: intro, quantities, notes (text targets only).
std::vector<std::string> render_text(const Section& s);

/// The section as report.html's <section>: heading, intro, the quantities as a
/// quantity/value/unit table, notes (HTML targets only). Defined in the plots library.
std::string render_html(const Section& s);

}  // namespace shipman::report
