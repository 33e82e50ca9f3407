// Writing designed gains into a fleet file by text surgery: only the value of the data attribute
// of <numeric name="formation/gains" .../> changes (or, when the model has no such field, one
// element is inserted before </custom>); every other byte stays as it was. XML comments and
// CDATA sections are skipped, so a commented-out field is never edited.
#ifndef FORMATION_SRC_DESIGN_MODEL_GAINS_H_
#define FORMATION_SRC_DESIGN_MODEL_GAINS_H_

#include <string>

#include "gains.h"

namespace formation {

// "k1 k2 k3 k4", each with up to 12 significant digits (designed gains print as rounded).
std::string FormatGainsField(const Gains& gains);

// The MJCF text with `gains` in formation/gains. Throws InputError naming `source` when the text
// has no <custom> section to insert into, or is malformed where it is scanned (an unterminated
// comment, tag or attribute).
std::string ReplaceGainsInMjcf(const std::string& mjcf, const Gains& gains,
                               const std::string& source);

// Reads `model_path`, writes the edited copy to `out_path` atomically (atomic_file.h). Throws
// InputError naming the model file, or `what` (the flag) and `out_path` on write failure.
void WriteModelWithGains(const std::string& model_path, const Gains& gains,
                         const std::string& out_path, const std::string& what);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_MODEL_GAINS_H_
