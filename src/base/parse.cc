#include "base/parse.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "base/errors.h"

namespace formation {
namespace {

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

}  // namespace

double ParseNumber(const std::string& raw, const std::string& what) {
  const std::string text = Trim(raw);
  if (text.empty()) throw InputError(what + ": expected a number, got an empty string");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
    throw InputError(what + ": expected a finite number, got '" + raw + "'");
  }
  return value;
}

std::vector<double> ParseNumberList(const std::string& text, char separator,
                                    const std::string& what) {
  std::vector<double> values;
  std::string item;
  std::istringstream stream(text);
  while (std::getline(stream, item, separator)) values.push_back(ParseNumber(item, what));
  if (!text.empty() && text.back() == separator) {
    throw InputError(what + ": expected a number after the last '" + std::string(1, separator) +
                     "' in '" + text + "'");
  }
  return values;
}

std::vector<std::string> SplitOn(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t begin = 0;
  while (true) {
    const size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::vector<std::string> SplitWords(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream stream(text);
  std::string word;
  while (stream >> word) words.push_back(word);
  return words;
}

}  // namespace formation
