#include "tests/fuzz/mutator.h"

#include <algorithm>
#include <sstream>

namespace swarm3d::fuzz {
namespace {

/// Values a user (or a cat on the keyboard) might put where a number, a name or a list goes.
const std::vector<std::string>& InterestingValues() {
  static const std::vector<std::string> kValues = {
      "", "~", "null", "0", "-0", "-1", "1", "2", "0.5", "-0.5", "1e308", "-1e308", "1e-320",
      "1e18", "1e300", "1e-300", "1e-17", "9223372036854775807", "9223372036854775808",
      "-9223372036854775809", "18446744073709551616", "4294967296", ".nan", ".inf", "-.inf",
      "nan", "inf", "NaN", "true", "false", "yes", "no", "[]", "{}", "[1, 2]", "[1, 2, 3]",
      "[0, 0, 0]", "[-1, -1, -1]", "[1e308, 1e308, 1e308]", "[[1, 2, 3]]", "[[1, 2, 3], [1, 2, 3]]",
      "{a: 1}", "{min: [0, 0, 0], max: [1, 1, 1]}", "\"x\"", "'10'", "'é𝛼ß'", "\"\\0\"",
      "\"\\e[31mred\"", "\"a\\nb\"", "!!str 10", "!!int 3", "!!binary aGk=", "!custom x",
      "&a 1", "*a", "*undefined", "0x10", "0o17", "1_000", "+5", "5.", ".5", "1e", "--1",
      "1,5", "cube", "truncated_octahedron", "coverage", "shape", "rendezvous", "formation",
      "grid_search", "levy", "list", "random", "follow", "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]",
      std::string(5000, 'x'), std::string("\xff\xfe\x00\x01", 4), "|\n  block", ">-\n  folded",
      "? complex\n: key", "[{id: 0, time: 1}]", "[{id: 99, time: -1}]"};
  return kValues;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

/// Dotted paths of "key:" lines, from their indentation.
void CollectKeys(const std::string& text, std::vector<std::string>& keys) {
  std::vector<std::pair<size_t, std::string>> stack;  // (indent, key)
  for (const std::string& line : Lines(text)) {
    const size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos || line[indent] == '#' || line[indent] == '-') continue;
    const size_t colon = line.find(':', indent);
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(indent, colon - indent);
    if (key.find_first_of(" {[\"'") != std::string::npos) continue;
    while (!stack.empty() && stack.back().first >= indent) stack.pop_back();
    std::string path;
    for (const auto& [i, k] : stack) path += k + ".";
    path += key;
    if (std::find(keys.begin(), keys.end(), path) == keys.end()) keys.push_back(path);
    stack.emplace_back(indent, key);
  }
}

}  // namespace

Mutator::Mutator(std::vector<std::string> corpus, uint64_t seed)
    : corpus_(std::move(corpus)), rng_(seed) {
  for (const auto& text : corpus_) CollectKeys(text, keys_);
  if (keys_.empty()) keys_.push_back("seed");
}

const std::string& Mutator::Value() { return InterestingValues()[Pick(InterestingValues().size())]; }

std::string Mutator::Next() {
  std::string text = corpus_.empty() ? std::string() : corpus_[Pick(corpus_.size())];
  const size_t n = 1 + Pick(4);
  for (size_t i = 0; i < n; ++i) text = Mutate(std::move(text));
  return text;
}

std::string Mutator::Mutate(std::string text) {
  std::vector<std::string> lines = Lines(text);
  const auto some_line = [&] { return lines.empty() ? size_t{0} : Pick(lines.size()); };
  switch (Pick(15)) {
    case 0:  // delete a line
      if (!lines.empty()) lines.erase(lines.begin() + static_cast<long>(some_line()));
      break;
    case 1:  // duplicate a line (duplicate keys)
      if (!lines.empty()) {
        const size_t i = some_line();
        lines.insert(lines.begin() + static_cast<long>(i), lines[i]);
      }
      break;
    case 2:  // swap two lines
      if (lines.size() > 1) std::swap(lines[some_line()], lines[some_line()]);
      break;
    case 3:
    case 4:
    case 5: {  // a value replaced by another type or an extreme
      if (lines.empty()) break;
      std::string& line = lines[some_line()];
      const size_t colon = line.find(':');
      if (colon != std::string::npos) line = line.substr(0, colon + 1) + " " + Value();
      break;
    }
    case 6:  // truncation
      return text.substr(0, text.empty() ? 0 : Pick(text.size()));
    case 7: {  // binary bytes
      std::string bytes;
      for (size_t i = 0, n = 1 + Pick(8); i < n; ++i) bytes += static_cast<char>(Pick(256));
      text.insert(text.empty() ? 0 : Pick(text.size()), bytes);
      return text;
    }
    case 8:  // flip a byte
      if (!text.empty()) text[Pick(text.size())] ^= static_cast<char>(1 + Pick(255));
      return text;
    case 9:  // re-indent a line
      if (!lines.empty()) {
        std::string& line = lines[some_line()];
        if (Pick(2) == 0 || line.empty() || line[0] != ' ') {
          line = std::string(1 + Pick(4), ' ') + line;
        } else {
          line = line.substr(std::min(line.size(), 1 + Pick(2)));
        }
      }
      break;
    case 10: {  // document markers, tags at the top
      static const char* kMarkers[] = {"---", "...", "--- !!map", "%YAML 1.2\n---", "--- |", "---\nseed: 2"};
      lines.insert(lines.begin() + static_cast<long>(lines.empty() ? 0 : Pick(lines.size() + 1)),
                   kMarkers[Pick(sizeof kMarkers / sizeof *kMarkers)]);
      break;
    }
    case 11: {  // a line of another file
      if (corpus_.empty()) break;
      const std::vector<std::string> other = Lines(corpus_[Pick(corpus_.size())]);
      if (!other.empty()) {
        lines.insert(lines.begin() + static_cast<long>(lines.empty() ? 0 : Pick(lines.size() + 1)),
                     other[Pick(other.size())]);
      }
      break;
    }
    case 12:
    case 13:  // a --set of a known key (or a slightly wrong one)
      lines.push_back("#@set " + keys_[Pick(keys_.size())] + (Pick(8) == 0 ? "x" : "") + "=" +
                      Value());
      break;
    case 14: {  // anchors, aliases and merge keys
      if (lines.empty()) break;
      std::string& line = lines[some_line()];
      const size_t colon = line.find(':');
      if (colon == std::string::npos) break;
      static const char* kForms[] = {" &a", " *a", " <<: *a", " !!str", " !!seq", " &a {x: 1}"};
      line.insert(colon + 1, kForms[Pick(sizeof kForms / sizeof *kForms)]);
      if (Pick(2) == 0) lines.push_back("<<: *a");
      break;
    }
  }
  return Join(lines);
}

}  // namespace swarm3d::fuzz
