// Writing designed gains into a fleet file by text surgery: only the value of the data attribute
// of <numeric name="formation/gains" .../> changes (or, when the model has no such field, one
// element is inserted before </custom>); every other byte stays as it was. XML comments and
// CDATA sections are skipped, so a commented-out field is never edited.
#ifndef FORMATION_SRC_DESIGN_MODEL_GAINS_H_
#define FORMATION_SRC_DESIGN_MODEL_GAINS_H_

#include <string>
#include <vector>

#include "fleet/gains.h"

namespace formation {

// "k1 k2 k3 k4", each with up to 12 significant digits (designed gains print as rounded).
std::string FormatGainsField(const Gains& gains);

// The MJCF text with `gains` in formation/gains. Throws InputError naming `source` when the text
// has no <custom> section to insert into, or is malformed where it is scanned (an unterminated
// comment, tag or attribute).
std::string ReplaceGainsInMjcf(const std::string& mjcf, const Gains& gains,
                               const std::string& source);

// The file attribute of every <include> of the text, in order (comments skipped).
std::vector<std::string> IncludedFiles(const std::string& mjcf, const std::string& source);

// Reads `model_path`, writes the edited copy to `out_path` atomically (atomic_file.h), and beside
// it a copy of each file the model includes by a relative path (drone.xml), so the copy compiles
// to the same model; an identical file already there is kept. Throws InputError naming the model
// file, or `what` (the flag) and the path: on a write failure, or when a file of that name
// beside `out_path` differs from the one the model includes (then nothing is written).
void WriteModelWithGains(const std::string& model_path, const Gains& gains,
                         const std::string& out_path, const std::string& what);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_MODEL_GAINS_H_
