// Error kinds that map to the CLI's exit statuses: InputError -> 2; anything else -> 1.
#ifndef FORMATION_SRC_BASE_ERRORS_H_
#define FORMATION_SRC_BASE_ERRORS_H_

#include <stdexcept>

namespace formation {

// Bad user input: a file, field or flag. The message names it and says what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace formation

#endif  // FORMATION_SRC_BASE_ERRORS_H_
