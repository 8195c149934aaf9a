#include "scenarios/yaml_section.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <sstream>
#include <system_error>

#include <yaml-cpp/eventhandler.h>

namespace swarm3d::scenarios::yaml_reader {

std::string Short(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string Printable(std::string_view text, size_t max_bytes) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_bytes) {
      // back off to the start of a UTF-8 character
      while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
      if (!out.empty() && (static_cast<unsigned char>(out.back()) & 0x80) != 0) out.pop_back();
      return out + "…";
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) {
    const std::string text = Printable(node.Scalar());
    return node.Tag() == "!" ? "\"" + text + "\"" : text;
  }
  if (node.IsSequence()) {
    // short lists of scalars read best as written
    bool flat = node.size() <= 8;
    for (size_t i = 0; flat && i < node.size(); ++i) flat = node[i].IsScalar();
    if (!flat) return "a list of " + std::to_string(node.size());
    std::string out = "[";
    for (size_t i = 0; i < node.size(); ++i) out += (i ? ", " : "") + Printable(node[i].Scalar(), 20);
    return out + "]";
  }
  return "a mapping";
}

std::string Got(const YAML::Node& node) { return " (got " + Describe(node) + ")"; }

/// Edit distance, for "did you mean".
size_t Levenshtein(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// " (did you mean 'x'?)" for the closest candidate within a third of the word, else "".
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  if (word.size() > 64) return "";  // no key is that long, and the distance would cost
  const std::string* best = nullptr;
  size_t best_distance = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const size_t d = Levenshtein(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = &c;
    }
  }
  return best ? " (did you mean '" + *best + "'?)" : "";
}

std::string JoinChoices(const std::vector<std::string>& choices) {
  std::string out;
  for (size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) out += i + 1 == choices.size() ? " or " : ", ";
    out += choices[i];
  }
  return out;
}

// scalar conversions: each fails at the node with its path

bool IsPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

double ToNumber(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (IsPlainScalar(node)) {
    std::string_view text = node.Scalar();
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (!text.empty() && ec == std::errc() && end == text.data() + text.size() &&
        std::isfinite(value)) {
      return value;
    }
  }
  ctx.Fail(node.Mark(), path, "expected a number" + Got(node));
}

int64_t ToInt(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (IsPlainScalar(node)) {
    std::string_view text = node.Scalar();
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    int64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (!text.empty() && ec == std::errc() && end == text.data() + text.size()) return value;
  }
  ctx.Fail(node.Mark(), path, "expected a whole number" + Got(node));
}

bool ToBool(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (IsPlainScalar(node)) {
    std::string text = node.Scalar();
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (text == "true" || text == "yes" || text == "on") return true;
    if (text == "false" || text == "no" || text == "off") return false;
  }
  ctx.Fail(node.Mark(), path, "expected true or false" + Got(node));
}

std::string ToString(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (node.IsScalar()) return node.Scalar();
  ctx.Fail(node.Mark(), path, "expected a name" + Got(node));
}

std::vector<double> ToNumberList(const Context& ctx, const YAML::Node& node,
                                 const std::string& path, size_t expected_size) {
  const std::string what =
      expected_size == 3 ? "expected [x, y, z]"
                         : (expected_size ? "expected a list of " + std::to_string(expected_size) +
                                                " numbers"
                                          : "expected a list of numbers");
  if (!node.IsSequence() || (expected_size && node.size() != expected_size)) {
    ctx.Fail(node.Mark(), path, what + Got(node));
  }
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(ToNumber(ctx, node[i], path + "[" + std::to_string(i) + "]"));
  }
  return values;
}

Vec3 ToVec3(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const std::vector<double> v = ToNumberList(ctx, node, path, 3);
  return {v[0], v[1], v[2]};
}

void CheckRange(const Context& ctx, const YAML::Node& node, const std::string& path,
                double value, const Range& range) {
  if (!range.Contains(value)) ctx.Fail(node.Mark(), path, range.Describe() + Got(node));
}

// whole documents

namespace {

/// Where each document starts; the parser's other events are not needed.
struct DocumentStarts : YAML::EventHandler {
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YAML::Node ReadSingleDocument(const Context& ctx, const std::string& text) {
  const auto at_line = [&](int line) { return ctx.file + ":" + std::to_string(line) + ": "; };
  DocumentStarts starts;
  YAML::Node doc;
  try {
    // yaml-cpp 0.7's LoadAll loops for ever on a stray ',' (jbeder/yaml-cpp#1040, fixed by
    // #1319 after 0.7): count the documents with our own parser, never past the second
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
    }
    // a "second document" where the first began is the parser stuck on a token
    if (starts.marks.size() == 2 && starts.marks[1].pos == starts.marks[0].pos) {
      throw LoadError(at_line(starts.marks[0].line + 1) +
                      "YAML syntax error: a value cannot start with this character");
    }
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
    // yaml-cpp's words for a flow or quote left open at the end
    const std::string why = e.msg == "bad file" ? "the file ends inside an unclosed [, { or quote, or nests too deeply"
                                                : Printable(e.msg, 120);
    throw LoadError(at_line(line) + "YAML syntax error: " + why);
  }
  if (starts.marks.empty() || (starts.marks.size() == 1 && doc.IsNull())) {
    throw LoadError(at_line(1) + "holds no scenario (the file is empty or only comments); "
                    "write at least its name, e.g. name: my_run");
  }
  if (starts.marks.size() > 1) {
    throw LoadError(at_line(starts.marks[1].line + 1) +
                    "a second YAML document (after --- or ...); a scenario file holds one");
  }
  return doc;
}

void RefuseTagsAndDeepNesting(const Context& ctx, const YAML::Node& node, const std::string& path,
                              int max_depth) {
  // "?" is an untagged plain node, "!" a quoted scalar; anything else was written as a tag
  const std::string& tag = node.Tag();
  if (!tag.empty() && tag != "?" && tag != "!") {
    constexpr std::string_view kCore = "tag:yaml.org,2002:";
    const std::string shown =
        tag.rfind(kCore, 0) == 0 ? "!!" + tag.substr(kCore.size()) : tag;
    ctx.Fail(node.Mark(), path, "YAML tags are not read (got " + Printable(shown, 40) + "); write the value alone");
  }
  if (max_depth <= 0 && (node.IsMap() || node.IsSequence())) {
    ctx.Fail(node.Mark(), path, "nested too deeply for a scenario");
  }
  if (node.IsMap()) {
    for (const auto& pair : node) {
      const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : "?";
      RefuseTagsAndDeepNesting(ctx, pair.first, path, max_depth - 1);
      RefuseTagsAndDeepNesting(ctx, pair.second,
                               path.empty() ? Printable(key, 40) : path + "." + Printable(key, 40),
                               max_depth - 1);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      RefuseTagsAndDeepNesting(ctx, node[i], path + "[" + std::to_string(i) + "]", max_depth - 1);
    }
  }
}

void FailAtPath(const Context& ctx, const YAML::Node& doc, const std::string& path,
                const std::string& message) {
  YAML::Mark mark;  // line 1
  YAML::Node cursor = doc;
  size_t begin = 0;
  while (begin <= path.size() && cursor.IsMap()) {
    const size_t end = std::min(path.find('.', begin), path.size());
    const std::string key = path.substr(begin, end - begin);
    bool found = false;
    YAML::Node next;
    for (const auto& pair : cursor) {
      if (pair.first.IsScalar() && pair.first.Scalar() == key) {
        mark = pair.first.Mark();
        next.reset(pair.second);
        found = true;
        break;
      }
    }
    if (!found) break;
    cursor.reset(next);
    begin = end + 1;
  }
  ctx.Fail(mark, path, message);
}

}  // namespace swarm3d::scenarios::yaml_reader
