// The default of every optional fleet field (models/README.md lists them) and of the fleet
// generator, in one place: the loader, the generator and its command read them from here.
#ifndef FORMATION_SRC_FLEET_DEFAULTS_H_
#define FORMATION_SRC_FLEET_DEFAULTS_H_

namespace formation {

// formation/delay: the paper's law (network.h).
inline constexpr const char* kDefaultDelay = "sin2:0.15";
// formation/delay_rate_bound: d of Theorem 1.
inline constexpr double kDefaultDelayRateBound = 0.5;
inline constexpr double kDefaultSideslipDamping = 400.0;   // formation/sideslip_damping [N s/m]
inline constexpr double kDefaultMinSpeed = 1.0;            // formation/min_speed [m/s], actuation.h
inline constexpr double kDefaultDivergenceError = 5000.0;  // formation/divergence_error [m]
// formation/divergence_velocity_error: this many times the target speed ends a run as diverged.
inline constexpr double kDefaultDivergenceSpeedFactor = 5.0;

// Safety (fleet/safety_spec.h, flight/safety.h).
inline constexpr double kDefaultSafetyMargin = 0.5;    // formation/safety_margin [m]
inline constexpr double kDefaultSafetyRate = 4.0;      // formation/safety_rate lambda [1/s]
inline constexpr double kDefaultSafetyBuffer = 0.15;   // formation/safety_buffer [m]
inline constexpr double kDefaultSensingRange = 60.0;   // formation/sensing_range [m]
inline constexpr const char* kDefaultSensingDelay = "none";  // formation/sensing_delay

// What `formation generate` writes unless told otherwise (fleet_generator.h).
inline constexpr double kDefaultTargetSpeed = 50;       // |xi*| [m/s]
inline constexpr double kDefaultTargetHeadingDeg = 45;  // heading of xi* [degrees]

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_DEFAULTS_H_
