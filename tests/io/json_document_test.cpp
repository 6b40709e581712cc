// The JSON tree: every kind of value read back with its place, escapes resolved, and each kind
// of malformed text refused at the character that does not fit.
#include "mrta/io/json_document.hpp"

#include "mrta/core/error.hpp"

#include <gmock/gmock.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <string>
#include <vector>

namespace mrta::io {
namespace {

using ::testing::HasSubstr;
using Kind = JsonValue::Kind;

TEST(JsonDocument, ReadsEveryKindOfValueWithItsPlace) {
  const std::string text =
      "{\n  \"a\": [1, -2.5e3, 0],\n  \"b\": {\"t\": true, \"f\": false},\n  \"n\": null,\n"
      "  \"s\": \"x\\\"y\\\\z\\n\\u00e9\\ud83d\\ude00\"\n}";
  const JsonDocument doc = JsonDocument::parse(text, "t.json");
  const JsonValue root = doc.root();
  ASSERT_TRUE(root.is_object());
  ASSERT_EQ(root.size(), 4u);
  EXPECT_EQ(root.key(0).text(), "a");
  EXPECT_EQ(root.key(0).line(), 2);
  EXPECT_EQ(root.key(0).column(), 3);

  const JsonValue a = *root.find("a");
  ASSERT_TRUE(a.is_array());
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a.line(), 2);
  EXPECT_EQ(a.column(), 8);
  EXPECT_EQ(a.item(0).text(), "1");
  EXPECT_TRUE(a.item(0).integral());
  EXPECT_EQ(a.item(1).text(), "-2.5e3");
  EXPECT_FALSE(a.item(1).integral());
  EXPECT_EQ(a.item(1).column(), 12);
  EXPECT_EQ(a.item(2).text(), "0");

  const JsonValue b = *root.find("b");
  EXPECT_EQ(b.kind(), Kind::Object);
  EXPECT_TRUE(b.find("t")->boolean());
  EXPECT_FALSE(b.find("f")->boolean());
  EXPECT_EQ(b.find("f")->kind(), Kind::Bool);
  EXPECT_FALSE(b.find("missing").has_value());
  EXPECT_TRUE(root.find("n")->is_null());
  EXPECT_EQ(root.find("n")->line(), 4);

  const JsonValue s = *root.find("s");
  EXPECT_EQ(s.kind(), Kind::String);
  EXPECT_EQ(s.text(), "x\"y\\z\n\xC3\xA9\xF0\x9F\x98\x80");  // é and a surrogate pair as UTF-8
  EXPECT_EQ(s.describe(), "the string \"" + std::string(s.text()) + "\"");
  EXPECT_EQ(a.describe(), "a list");
  EXPECT_EQ(b.describe(), "a map");
  EXPECT_EQ(a.item(1).describe(), "'-2.5e3'");
}

TEST(JsonDocument, NestedContainersKeepTheirOwnItems) {
  // Items of inner containers are stored before their parent closes: each keeps its own.
  const JsonDocument doc = JsonDocument::parse(R"([[1, [2, 3]], {}, [], {"k": [4]}, 5])", "t.json");
  const JsonValue r = doc.root();
  ASSERT_EQ(r.size(), 5u);
  ASSERT_EQ(r.item(0).size(), 2u);
  EXPECT_EQ(r.item(0).item(0).text(), "1");
  ASSERT_EQ(r.item(0).item(1).size(), 2u);
  EXPECT_EQ(r.item(0).item(1).item(1).text(), "3");
  EXPECT_TRUE(r.item(1).is_object());
  EXPECT_EQ(r.item(1).size(), 0u);
  EXPECT_EQ(r.item(2).size(), 0u);
  EXPECT_EQ(r.item(3).find("k")->item(0).text(), "4");
  EXPECT_EQ(r.item(4).text(), "5");
  EXPECT_EQ(r.item(4).column(), 35);
}

TEST(JsonDocument, ByteOrderMarkAndBlanksAroundTheValue) {
  const JsonDocument doc = JsonDocument::parse("\xEF\xBB\xBF \r\n\t 7 \n", "t.json");
  EXPECT_EQ(doc.root().text(), "7");
  EXPECT_EQ(doc.root().line(), 2);
  EXPECT_EQ(doc.root().column(), 3);
}

struct BadJson {
  std::string text;
  std::string place;  // LINE:COL
  std::string expected;
};

TEST(JsonDocument, MalformedTextsNameThePlace) {
  const std::vector<BadJson> cases = {
      {"", "1:1", "the text is empty"},
      {"{\"a\": 1,}", "1:9", "a trailing ','"},
      {"[1, 2", "1:6", "the text ends inside a list"},
      {"{\"a\" 1}", "1:6", "expected ':'"},
      {"{a: 1}", "1:2", "a key must be a string"},
      {"[01]", "1:3", "leading zero"},
      {"[1.]", "1:4", "digits after '.'"},
      {"[1e]", "1:4", "digits in its exponent"},
      {"[-]", "1:3", "a number needs digits"},
      {"[\"ab", "1:5", "the text ends inside a string"},
      {"[\"a\tb\"]", "1:4", "raw control character"},
      {"[\"\\q\"]", "1:4", "unknown escape '\\q'"},
      {"[\"\\u12g4\"]", "1:7", "four hex digits"},
      {"[1 2]", "1:4", "expected ',' or ']'"},
      {"{\"a\": 1} x", "1:10", "unexpected text after"},
      {"[NaN]", "1:2", "unexpected 'N'"},
      {"[tru]", "1:2", "unexpected word"},
      {"{\n  \"a\":\n  }", "3:3", "unexpected '}'"},
      {std::string(501, '[') + std::string(501, ']'), "1:501", "nested more than 500 levels"},
  };
  for (const BadJson& c : cases) {
    try {
      JsonDocument::parse(c.text, "bad.json");
      ADD_FAILURE() << c.text << ": no error";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.json:" + c.place + ": JSON syntax error: ")) << c.text;
      EXPECT_THAT(e.what(), HasSubstr(c.expected)) << c.text;
    }
  }
  // 500 levels are allowed.
  EXPECT_NO_THROW(JsonDocument::parse(std::string(500, '[') + std::string(500, ']'), "ok.json"));
}

TEST(JsonDocument, StopsWhenAskedTo) {
  const std::atomic<bool> stop{true};
  std::string big = "[";
  for (int i = 0; i < 20000; ++i) big += "1,";
  big += "1]";
  EXPECT_THROW(JsonDocument::parse(big, "big.json", StopToken(&stop)), Interrupted);
  EXPECT_EQ(JsonDocument::parse(big, "big.json").root().size(), 20001u);
}

TEST(JsonDocument, YamlTreeTakesTheSameForm) {
  const YAML::Node y = YAML::Load("a: [1, -2.5, '3', x]\nb: {t: true, n: ~, e: }\nc: \"7\"\n");
  const JsonDocument doc = JsonDocument::from_yaml(y);
  const JsonValue r = doc.root();
  ASSERT_TRUE(r.is_object());
  const JsonValue a = *r.find("a");
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a.item(0).kind(), Kind::Number);
  EXPECT_TRUE(a.item(0).integral());
  EXPECT_EQ(a.item(1).kind(), Kind::Number);
  EXPECT_FALSE(a.item(1).integral());
  EXPECT_EQ(a.item(2).kind(), Kind::String);  // quoted: a string, though it reads as a number
  EXPECT_EQ(a.item(3).kind(), Kind::String);
  EXPECT_EQ(a.line(), 1);
  EXPECT_EQ(a.column(), 4);
  const JsonValue b = *r.find("b");
  EXPECT_TRUE(b.find("t")->boolean());
  EXPECT_TRUE(b.find("n")->is_null());
  EXPECT_TRUE(b.find("e")->is_null());
  EXPECT_EQ(r.find("c")->kind(), Kind::String);
  EXPECT_EQ(r.find("c")->line(), 3);
}

}  // namespace
}  // namespace mrta::io
