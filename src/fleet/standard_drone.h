// The standard drone: models/drone.xml, compiled into the binary at build time (CMake reads the
// file), so the generator and in-memory models use the one definition from any folder.
#ifndef FORMATION_SRC_FLEET_STANDARD_DRONE_H_
#define FORMATION_SRC_FLEET_STANDARD_DRONE_H_

#include <string>

namespace formation {

// The name fleets include it by: <include file="drone.xml"/>, beside the including file.
inline constexpr const char* kStandardDroneFile = "drone.xml";

// The text of models/drone.xml as it was when this binary was built.
const std::string& StandardDroneXml();

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_STANDARD_DRONE_H_
