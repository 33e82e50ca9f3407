// Numbers in messages: the shortest "%g" text, as every error and divergence reason prints them.
#ifndef FORMATION_SRC_BASE_FORMAT_H_
#define FORMATION_SRC_BASE_FORMAT_H_

#include <string>

namespace formation {

std::string FormatNumber(double value);

}  // namespace formation

#endif  // FORMATION_SRC_BASE_FORMAT_H_
