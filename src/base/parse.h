// Strict parsing of numbers and lists from flags and model fields. Every failure throws
// InputError naming `what` (a flag or a field) and the text that was rejected.
#ifndef FORMATION_SRC_BASE_PARSE_H_
#define FORMATION_SRC_BASE_PARSE_H_

#include <string>
#include <vector>

namespace formation {

// A whole-string finite double ("1e-3", "-2"); rejects "", "1x", "nan", "inf".
double ParseNumber(const std::string& text, const std::string& what);

// Numbers separated by `separator` (surrounding blanks allowed); rejects empty items.
std::vector<double> ParseNumberList(const std::string& text, char separator,
                                    const std::string& what);

// Splits on `separator`, keeping empty parts ("a::b" -> "a", "", "b"): the fields of a law spec.
std::vector<std::string> SplitOn(const std::string& text, char separator);

// Splits on any whitespace; empty tokens are dropped.
std::vector<std::string> SplitWords(const std::string& text);

}  // namespace formation

#endif  // FORMATION_SRC_BASE_PARSE_H_
