// How the study report's table shows a varied value.
#include <gtest/gtest.h>

#include "io/document.hpp"
#include "studies/study_report.hpp"

namespace labrador::studies {
namespace {

io::Node text(const std::string& s) {
  io::Node n;
  n.kind = io::Node::Kind::string;
  n.string = s;
  return n;
}

TEST(StudyReport, DrawnValuesShowFiveSignificantFigures) {
  EXPECT_EQ(shown_input(text("53.33700983035423 mph")), "53.337 mph");
  EXPECT_EQ(shown_input(text("0.0123456789 m")), "0.012346 m");
  io::Node x;
  x.kind = io::Node::Kind::floating;
  x.floating = 0.04123456789;
  EXPECT_EQ(shown_input(x), "0.041235");
}

TEST(StudyReport, TextAndWholeNumbersShowAsWritten) {
  EXPECT_EQ(shown_input(text("notch 3")), "notch 3");
  EXPECT_EQ(shown_input(text("1 in 50")), "1 in 50");
  io::Node n;
  n.kind = io::Node::Kind::integer;
  n.integer = 123456789;
  EXPECT_EQ(shown_input(n), "123456789");
}

}  // namespace
}  // namespace labrador::studies
