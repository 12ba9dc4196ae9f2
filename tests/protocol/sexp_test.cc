#include "client-agent/protocol/sexp.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ss2d::agent {
namespace {

using ::testing::HasSubstr;

TEST(SexpTest, ParsesAtomsNumbersAndNestedLists) {
  const std::string text = "(see 12 ((f c) 0.5 -3.25e+01) ((b) 1 2))";
  absl::StatusOr<SexpTree> tree = SexpTree::Parse(text);
  ASSERT_TRUE(tree.ok()) << tree.status();
  const SexpNode root = tree->root();
  ASSERT_EQ(root.size(), 1u);
  const SexpNode see = root[0];
  ASSERT_TRUE(see.is_list());
  ASSERT_EQ(see.size(), 4u);
  EXPECT_TRUE(see[0].IsAtom("see"));
  EXPECT_EQ(*see[1].AsInt(), 12);
  const SexpNode flag = see[2];
  ASSERT_EQ(flag.size(), 3u);
  ASSERT_TRUE(flag[0].is_list());
  EXPECT_EQ(flag[0].source(), "(f c)");
  EXPECT_TRUE(flag[0][1].IsAtom("c"));
  EXPECT_DOUBLE_EQ(*flag[1].AsDouble(), 0.5);
  EXPECT_DOUBLE_EQ(*flag[2].AsDouble(), -32.5);
  EXPECT_EQ(see[3].begin(), text.find("((b)"));
  EXPECT_EQ(see[3].end(), text.size() - 1);
}

TEST(SexpTest, QuotedStringsKeepParenthesesAndSpaces) {
  absl::StatusOr<SexpTree> tree = SexpTree::Parse("(hear 5 self \"a)b (c\" \"\")");
  ASSERT_TRUE(tree.ok()) << tree.status();
  const SexpNode hear = tree->root()[0];
  ASSERT_EQ(hear.size(), 5u);
  EXPECT_TRUE(hear[3].is_string());
  EXPECT_EQ(hear[3].text(), "a)b (c");
  EXPECT_EQ(hear[3].source(), "\"a)b (c\"");
  EXPECT_TRUE(hear[4].is_string());
  EXPECT_EQ(hear[4].text(), "");
  EXPECT_FALSE(hear[3].AsDouble().ok());
}

TEST(SexpTest, StringMayTouchAtomsAndParens) {
  absl::StatusOr<SexpTree> tree = SexpTree::Parse("(p\"Opp\"5)");
  ASSERT_TRUE(tree.ok()) << tree.status();
  const SexpNode p = tree->root()[0];
  ASSERT_EQ(p.size(), 3u);
  EXPECT_TRUE(p[0].IsAtom("p"));
  EXPECT_EQ(p[1].text(), "Opp");
  EXPECT_EQ(*p[2].AsInt(), 5);
}

TEST(SexpTest, TrailingNulAndWhitespaceAreAllowed) {
  const std::string text("(think)\0\0 \n", 11);
  absl::StatusOr<SexpTree> tree = SexpTree::Parse(text);
  ASSERT_TRUE(tree.ok()) << tree.status();
  EXPECT_TRUE(tree->root()[0][0].IsAtom("think"));
}

TEST(SexpTest, DataAfterNulIsAnError) {
  const std::string text("(think)\0(x)", 11);
  absl::StatusOr<SexpTree> tree = SexpTree::Parse(text);
  ASSERT_FALSE(tree.ok());
  EXPECT_THAT(tree.status().message(), HasSubstr("offset 8"));
}

TEST(SexpTest, SeveralTopLevelExpressions) {
  absl::StatusOr<SexpTree> tree = SexpTree::Parse("(dash 80)(turn_neck -30) (done)");
  ASSERT_TRUE(tree.ok()) << tree.status();
  ASSERT_EQ(tree->root().size(), 3u);
  EXPECT_TRUE(tree->root()[1][0].IsAtom("turn_neck"));
  EXPECT_EQ(*tree->root()[1][1].AsInt(), -30);
}

TEST(SexpTest, ErrorsNameTheOffset) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const Case cases[] = {
      {"(a (b)", "unclosed '(' at offset 0"},
      {"(a))", "unbalanced ')' at offset 3"},
      {"(say \"abc)", "unterminated string at offset 5"},
      {"", "no expression"},
      {"  \n ", "no expression"},
  };
  for (const Case& c : cases) {
    absl::StatusOr<SexpTree> tree = SexpTree::Parse(c.text);
    ASSERT_FALSE(tree.ok()) << c.text;
    EXPECT_EQ(tree.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(tree.status().message(), HasSubstr(c.expected)) << c.text;
  }
}

TEST(SexpTest, LimitsAreEnforced) {
  SexpLimits limits;
  limits.max_depth = 3;
  EXPECT_TRUE(SexpTree::Parse("(((a)))", limits).ok());
  absl::StatusOr<SexpTree> deep = SexpTree::Parse("((((a))))", limits);
  ASSERT_FALSE(deep.ok());
  EXPECT_THAT(deep.status().message(), HasSubstr("nesting too deep at offset 3"));

  limits = SexpLimits();
  limits.max_nodes = 4;
  EXPECT_TRUE(SexpTree::Parse("(a b c)", limits).ok());  // root + 4
  EXPECT_FALSE(SexpTree::Parse("(a b c d)", limits).ok());

  limits = SexpLimits();
  limits.max_input_bytes = 8;
  EXPECT_TRUE(SexpTree::Parse("(abcdef)", limits).ok());
  EXPECT_FALSE(SexpTree::Parse("(abcdefg)", limits).ok());
}

TEST(SexpTest, NumberConversion) {
  absl::StatusOr<SexpTree> tree =
      SexpTree::Parse("(1 -0 2.5 1e-05 -9.25841e-05 inf nan 1x 3.0 2147483648 +1)");
  ASSERT_TRUE(tree.ok()) << tree.status();
  const SexpNode list = tree->root()[0];
  EXPECT_EQ(*list[0].AsInt(), 1);
  EXPECT_DOUBLE_EQ(*list[1].AsDouble(), 0.0);
  EXPECT_DOUBLE_EQ(*list[2].AsDouble(), 2.5);
  EXPECT_DOUBLE_EQ(*list[3].AsDouble(), 1e-05);
  EXPECT_DOUBLE_EQ(*list[4].AsDouble(), -9.25841e-05);
  EXPECT_FALSE(list[5].AsDouble().ok());
  EXPECT_FALSE(list[6].AsDouble().ok());
  EXPECT_FALSE(list[7].AsDouble().ok());
  EXPECT_FALSE(list[8].AsInt().ok());  // not an integer
  EXPECT_DOUBLE_EQ(*list[8].AsDouble(), 3.0);
  EXPECT_FALSE(list[9].AsInt().ok());  // out of int range
  EXPECT_FALSE(list[10].AsDouble().ok());
  EXPECT_THAT(list[7].AsDouble().status().message(), HasSubstr("offset"));
}

}  // namespace
}  // namespace ss2d::agent
