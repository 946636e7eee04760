// The reports' document model (src/report/report_document.hpp): one section's rows
// rendered as report.txt's 1965 layout and as report.html's table, each row written
// once; and the rows of the steering gear, built once, appearing in both reports.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "report/report_document.hpp"
#include "report/report_sections.hpp"
#include "report_fixture.hpp"
#include "shipman/core/units.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/report/html_report.hpp"
#include "shipman/report/text_report.hpp"

using namespace shipman;
using namespace shipman::report;
using shipman::test::mariner_prediction;

namespace {

Section example_section() {
  Section s("gear", "Steering gear", "STEERING GEAR");
  s.intro = {text_line("STEERING GEAR"), text_line(""), html_line("<p>The gear.</p>")};
  const QuantityUnit rate{units::kDegree, "DEG/SEC", "deg/s"};
  s.quantities = {
      {"RUDDER RATE", "rudder rate", 2.32 * units::kDegree, rate},
      {"TIME LAG", "time lag", std::nullopt, {1.0, "SEC", "s"}},
      {"OFFSET", "offset", -0.125, {1.0, "FT", "ft"}, 3, 1},
  };
  Quantity text_only("TEXT ONLY", "", 1.0, {1.0, "", ""});
  text_only.target = Target::Text;
  Quantity html_only("", "html only", 2.0, {1.0, "", ""});
  html_only.target = Target::Html;
  s.quantities.push_back(text_only);
  s.quantities.push_back(html_only);
  s.caption = "Gear & rudder";
  s.notes = {text_line("  END"), html_line("<p class=\"note\">End.</p>")};
  return s;
}

TEST(ReportDocument, SectionAsTextInThe1965Layout) {
  const std::vector<std::string> lines = render_text(example_section());
  const std::vector<std::string> expected = {
      "STEERING GEAR",
      "",
      "  RUDDER RATE .................................. =         2.32  DEG/SEC",
      "  TIME LAG ..................................... =            -  SEC",
      "  OFFSET ....................................... =       -0.125  FT",
      "  TEXT ONLY .................................... =         1.00  ",
      "  END",
  };
  EXPECT_EQ(lines, expected);
}

TEST(ReportDocument, SameSectionAsHtmlTable) {
  const std::string html = render_html(example_section());
  const std::string expected =
      "<section id=\"gear\"><h2>Steering gear</h2>\n"
      "<p>The gear.</p>\n"
      "<div class=\"block\">\n"
      "<h3>Gear &amp; rudder</h3>\n"
      "<table class=\"kv\">\n"
      "<thead><tr><th>quantity</th><th>value</th><th>unit</th></tr></thead>\n"
      "<tbody>\n"
      "<tr><td>rudder rate</td><td>2.32</td><td>deg/s</td></tr>\n"
      "<tr><td>time lag</td><td>–</td><td>s</td></tr>\n"
      "<tr><td>offset</td><td>−0.1</td><td>ft</td></tr>\n"
      "<tr><td>html only</td><td>2.00</td><td></td></tr>\n"
      "</tbody></table></div>\n"
      "<p class=\"note\">End.</p>\n"
      "</section>\n";
  EXPECT_EQ(html, expected);
}

TEST(ReportDocument, RowsWrittenOnceAppearInBothReports) {
  const Prediction& p = mariner_prediction();
  const std::string text = text_report(p);
  const std::string html = html_report(p, {});
  const std::vector<Quantity> rows = steering_rows(p);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].text_label, "RUDDER RATE");
  for (const Quantity& q : rows) {
    Section one("x", "x", "X");
    one.quantities = {q};
    EXPECT_NE(text.find(render_text(one).at(0) + "\n"), std::string::npos) << q.text_label;
    const std::string table = render_html(one);
    const std::size_t row = table.find("<tr><td>");
    const std::string cells = table.substr(row, table.find('\n', row) - row);
    EXPECT_NE(html.find(cells), std::string::npos) << cells;
  }
}

TEST(ReportDocument, ShipDataTakesTheHullModelsRows) {
  const Prediction& p = mariner_prediction();
  HullRows hull = hull_rows(p, prediction_model(p));
  const std::size_t particulars = hull.particulars.size();
  hull.particulars.insert(hull.particulars.begin(), Quantity("EXTRA ROW", "extra row", 1.5, {1.0, "", ""}));
  const Section s = ship_data_section(p, hull);
  ASSERT_EQ(s.quantities.size(), particulars + 1 + steering_rows(p).size());
  EXPECT_EQ(s.quantities.front().text_label, "EXTRA ROW");
  EXPECT_EQ(s.quantities.back().text_label, "MAXIMUM RUDDER ANGLE");
  EXPECT_NE(render_html(s).find("<tr><td>extra row</td><td>1.50</td><td></td></tr>"), std::string::npos);
}

}  // namespace
