#include "design/model_gains.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "base/atomic_file.h"
#include "base/errors.h"

namespace formation {
namespace {

struct Attribute {
  std::string name;
  size_t value_begin = 0, value_end = 0;  // the value's span (without quotes)
};

struct Tag {
  std::string name;  // "numeric", "/custom", ...
  size_t begin = 0;  // '<'
  size_t end = 0;    // '>'
  bool self_closing = false;
  std::vector<Attribute> attributes;
  const Attribute* Find(const std::string& attribute) const {
    for (const Attribute& a : attributes) {
      if (a.name == attribute) return &a;
    }
    return nullptr;
  }
};

bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' ||
         c == '.';
}

// Every element tag of the text, outside comments, CDATA, processing instructions and DOCTYPE.
std::vector<Tag> ScanTags(const std::string& text, const std::string& source) {
  std::vector<Tag> tags;
  size_t pos = 0;
  auto skip_to = [&](const char* terminator, const char* what) {
    const size_t end = text.find(terminator, pos);
    if (end == std::string::npos) throw InputError(source + ": unterminated " + what);
    pos = end + std::string(terminator).size();
  };
  while ((pos = text.find('<', pos)) != std::string::npos) {
    if (text.compare(pos, 4, "<!--") == 0) {
      skip_to("-->", "XML comment");
      continue;
    }
    if (text.compare(pos, 9, "<![CDATA[") == 0) {
      skip_to("]]>", "CDATA section");
      continue;
    }
    if (text.compare(pos, 2, "<?") == 0) {
      skip_to("?>", "processing instruction");
      continue;
    }
    if (text.compare(pos, 2, "<!") == 0) {
      skip_to(">", "declaration");
      continue;
    }
    Tag tag;
    tag.begin = pos;
    size_t i = pos + 1;
    if (i < text.size() && text[i] == '/') ++i;  // a closing tag
    while (i < text.size() && IsNameChar(text[i])) ++i;
    tag.name = text.substr(pos + 1, i - pos - 1);
    for (;;) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size()) throw InputError(source + ": unterminated tag <" + tag.name);
      if (text[i] == '>') break;
      if (text[i] == '/' && i + 1 < text.size() && text[i + 1] == '>') {
        tag.self_closing = true;
        ++i;
        break;
      }
      Attribute a;
      const size_t name_begin = i;
      while (i < text.size() && IsNameChar(text[i])) ++i;
      a.name = text.substr(name_begin, i - name_begin);
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (a.name.empty() || i >= text.size() || text[i] != '=') {
        throw InputError(source + ": malformed attribute in <" + tag.name + "> at byte " +
                         std::to_string(name_begin));
      }
      ++i;
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size() || (text[i] != '"' && text[i] != '\'')) {
        throw InputError(source + ": unquoted attribute '" + a.name + "' in <" + tag.name + ">");
      }
      const char quote = text[i];
      a.value_begin = i + 1;
      a.value_end = text.find(quote, a.value_begin);
      if (a.value_end == std::string::npos) {
        throw InputError(source + ": unterminated attribute '" + a.name + "' in <" + tag.name +
                         ">");
      }
      i = a.value_end + 1;
      tag.attributes.push_back(a);
    }
    tag.end = i;
    tags.push_back(tag);
    pos = i + 1;
  }
  return tags;
}

std::string AttributeValue(const std::string& text, const Attribute& a) {
  return text.substr(a.value_begin, a.value_end - a.value_begin);
}

}  // namespace

std::string FormatGainsField(const Gains& gains) {
  std::string out;
  char buffer[64];
  for (double k : gains.AsArray()) {
    std::snprintf(buffer, sizeof(buffer), "%.12g", k);
    if (!out.empty()) out += ' ';
    out += buffer;
  }
  return out;
}

std::string ReplaceGainsInMjcf(const std::string& mjcf, const Gains& gains,
                               const std::string& source) {
  const std::vector<Tag> tags = ScanTags(mjcf, source);
  const std::string data = FormatGainsField(gains);
  for (const Tag& tag : tags) {
    if (tag.name != "numeric") continue;
    const Attribute* name = tag.Find("name");
    if (name == nullptr || AttributeValue(mjcf, *name) != "formation/gains") continue;
    if (const Attribute* value = tag.Find("data")) {
      return mjcf.substr(0, value->value_begin) + data + mjcf.substr(value->value_end);
    }
    // No data attribute: add one just before the tag's end.
    const size_t at = tag.self_closing ? tag.end - 1 : tag.end;
    return mjcf.substr(0, at) + " data=\"" + data + "\"" + mjcf.substr(at);
  }
  const std::string element =
      "<numeric name=\"formation/gains\" size=\"4\" data=\"" + data + "\"/>";
  for (const Tag& tag : tags) {
    if (tag.name == "custom" && tag.self_closing) {
      return mjcf.substr(0, tag.begin) + "<custom>" + element + "</custom>" +
             mjcf.substr(tag.end + 1);
    }
    if (tag.name != "/custom") continue;
    // Insert on its own line, indented one step deeper than </custom>, when </custom> starts
    // its line; otherwise right before it.
    const size_t line_begin =
        mjcf.rfind('\n', tag.begin) == std::string::npos ? 0 : mjcf.rfind('\n', tag.begin) + 1;
    const std::string indent = mjcf.substr(line_begin, tag.begin - line_begin);
    if (indent.find_first_not_of(" \t") == std::string::npos) {
      return mjcf.substr(0, line_begin) + indent + "  " + element + "\n" + mjcf.substr(line_begin);
    }
    return mjcf.substr(0, tag.begin) + element + mjcf.substr(tag.begin);
  }
  throw InputError(source + ": no <custom> section to hold formation/gains");
}

std::vector<std::string> IncludedFiles(const std::string& mjcf, const std::string& source) {
  std::vector<std::string> files;
  for (const Tag& tag : ScanTags(mjcf, source)) {
    if (tag.name != "include") continue;
    if (const Attribute* file = tag.Find("file")) files.push_back(AttributeValue(mjcf, *file));
  }
  return files;
}

namespace {

std::optional<std::string> ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void WriteModelWithGains(const std::string& model_path, const Gains& gains,
                         const std::string& out_path, const std::string& what) {
  namespace fs = std::filesystem;
  const auto text = ReadWholeFile(model_path);
  if (!text) throw InputError(model_path + ": cannot read the model file");
  const std::string edited = ReplaceGainsInMjcf(*text, gains, model_path);
  // MuJoCo resolves an include from the including file's folder: the copy needs each relative
  // one beside it (e.g. drone.xml). All are checked before anything is written.
  const fs::path from = fs::path(model_path).parent_path();
  const fs::path to = fs::path(out_path).parent_path();
  std::vector<std::pair<std::string, std::string>> missing;  // path beside the copy, its text
  for (const std::string& file : IncludedFiles(*text, model_path)) {
    if (fs::path(file).is_absolute()) continue;
    const std::string source = (from / file).string();
    const auto included = ReadWholeFile(source);
    if (!included) {
      throw InputError(model_path + ": cannot read its <include file=\"" + file + "\"> (" + source +
                       ")");
    }
    const std::string beside = (to / file).string();
    if (const auto existing = ReadWholeFile(beside)) {
      if (*existing != *included) {
        throw InputError(what + ": " + beside + " exists and differs from " + source +
                         ", which the model includes; write the model into another folder or "
                         "remove that file");
      }
      continue;
    }
    missing.emplace_back(beside, *included);
  }
  WriteFileAtomically(out_path, edited, what);
  try {
    for (const auto& [path, contents] : missing) WriteFileAtomically(path, contents, what);
  } catch (...) {
    std::error_code ignored;
    fs::remove(out_path, ignored);
    for (const auto& [path, contents] : missing) fs::remove(path, ignored);
    throw;
  }
}

}  // namespace formation
