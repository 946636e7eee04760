#pragma once
// Pieces of the prediction's report.html that the study's report.html uses too
// (src/report/html_page.cpp defines them); private to the plots library.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/report/html_report.hpp"

namespace shipman::html_parts {

/// The page's style sheet (the prediction report's).
std::string style();
/// A table as the prediction report draws it: `head` cells are HTML (see `th`), the
/// rows' cells text (escaped here).
std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
                  const std::string& cls = "", const std::string& caption = "");
/// A heading cell: the name, and the unit below it.
std::string th(const std::string& name, const std::string& unit = "");
/// The plots as figures, in the order given (PNG inlined, the files linked).
std::string figures(const std::vector<HtmlPlot>& plots);
/// A number with `decimals` decimals, minus as U+2212; "–" when missing or not finite.
std::string num(const std::optional<double>& v, int decimals);
std::string escape(std::string_view s);

}  // namespace shipman::html_parts
