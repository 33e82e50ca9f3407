// formation generate: write a fleet file (models/README.md) from a shape, a topology and a seed.
#include <charconv>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "base/errors.h"
#include "base/output_paths.h"
#include "base/parse.h"
#include "cli/commands.h"
#include "fleet/fleet_generator.h"
#include "fleet/gains.h"
#include "fleet/model.h"
#include "reports/command_reports.h"

namespace formation::cli {
namespace {

// Shortest text that reads back as the same double.
std::string Exact(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string GainsText(const Gains& k) {
  return Exact(k.k1) + "," + Exact(k.k2) + "," + Exact(k.k3) + "," + Exact(k.k4);
}

std::string NumbersText(const std::vector<int>& numbers) {
  std::string text;
  for (int number : numbers) text += (text.empty() ? "" : ",") + std::to_string(number);
  return text;
}

// The flags as typed; their defaults are GeneratorOptions' (fleet_generator.h).
struct GenerateFlags {
  explicit GenerateFlags(const GeneratorOptions& d = {})
      : shape(ToString(d.shape)),
        radius(d.radius),
        topology(ToString(d.topology)),
        chords(d.chords),
        informed(NumbersText(d.informed)),
        seed(std::to_string(d.seed)),
        start(Exact(d.start.x()) + "," + Exact(d.start.y())),
        spread(d.spread),
        assign(ToString(d.assign)),
        target_speed(d.target_speed),
        target_heading(d.target_heading_deg),
        gains(GainsText(d.gains)),
        delay(d.delay),
        delay_rate_bound(d.delay_rate_bound),
        safety_filter(d.safety_filter ? "on" : "off") {}
  int n = 0;
  std::string shape;
  double radius;
  std::string topology;
  int chords;
  std::string informed;
  std::string seed;
  std::string start;
  double spread;
  std::string assign;
  double target_speed;
  double target_heading;
  std::string gains;
  std::string delay;
  double delay_rate_bound;
  std::string safety_filter;
  std::string reserve, informed_backup, reform, events;
  std::string name;
  std::string out;
};

std::string Quoted(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-+.,:/=") == std::string::npos;
  if (plain) return text;
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// A whole number in [0, 2^64); CLI11 would wrap "-1" around.
std::uint64_t ParseSeed(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  std::uint64_t seed = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (!digits || result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    throw InputError("--seed: expected a whole number from 0 to 18446744073709551615, got '" +
                     text + "'");
  }
  return seed;
}

GeneratorOptions ToOptions(const GenerateFlags& f) {
  GeneratorOptions o;
  o.n = f.n;
  o.shape = ParseFleetShape(f.shape, "--shape");
  o.radius = f.radius;
  o.topology = ParseGeneratedTopology(f.topology, "--topology");
  o.chords = f.chords;
  o.informed = ParseDroneNumbers(f.informed, "--informed");
  o.seed = ParseSeed(f.seed);
  const std::vector<double> start = ParseNumberList(f.start, ',', "--start '" + f.start + "'");
  if (start.size() != 2) {
    throw InputError("--start: expected X,Y [m], got '" + f.start + "'");
  }
  o.start = Eigen::Vector2d(start[0], start[1]);
  o.spread = f.spread;
  o.assign = ParseStartAssignment(f.assign, "--assign");
  o.target_speed = f.target_speed;
  o.target_heading_deg = f.target_heading;
  o.gains = ParseGains(f.gains, "--gains");
  o.delay = f.delay;
  o.delay_rate_bound = f.delay_rate_bound;
  o.model_name = f.name;
  o.safety_filter = f.safety_filter == "on";
  o.reserve = f.reserve;
  o.informed_backup = f.informed_backup;
  o.reform = f.reform;
  o.events = f.events;
  return o;
}

// Every flag, so the command reproduces the file even if a default changes.
std::string CommandLine(const GeneratorOptions& o, const std::string& out) {
  return "build/formation generate --n " + std::to_string(o.n) + " --shape " + ToString(o.shape) +
         " --radius " + Exact(o.radius) + " --topology " + ToString(o.topology) + " --chords " +
         std::to_string(o.chords) + " --informed " + NumbersText(o.informed) + " --seed " +
         std::to_string(o.seed) + " --start " + Exact(o.start.x()) + "," + Exact(o.start.y()) +
         " --spread " + Exact(o.spread) + " --assign " + ToString(o.assign) + " --target-speed " +
         Exact(o.target_speed) + " --target-heading " + Exact(o.target_heading_deg) + " --gains " +
         GainsText(o.gains) + " --delay " + Quoted(o.delay) + " --delay-rate-bound " +
         Exact(o.delay_rate_bound) + " --safety-filter " + (o.safety_filter ? "on" : "off") +
         (o.reserve.empty() ? "" : " --reserve " + Quoted(o.reserve)) +
         (o.informed_backup.empty() ? "" : " --informed-backup " + Quoted(o.informed_backup)) +
         (o.reform.empty() ? "" : " --reform " + Quoted(o.reform)) +
         (o.events.empty() ? "" : " --events " + Quoted(o.events)) +
         (o.model_name.empty() ? "" : " --name " + o.model_name) + " --out " + Quoted(out);
}

}  // namespace

void AddGenerateCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand(
      "generate", "Write a fleet file (models/README.md): shape, topology, seeded initial states");
  auto f = std::make_shared<GenerateFlags>();
  sub->add_option("--n", f->n,
                  "Number of drones (" + std::to_string(kMinGeneratedDrones) + " to " +
                      std::to_string(kMaxGeneratedDrones) + ")")
      ->required();
  sub->add_option("--shape", f->shape, "polygon | line | v | grid")->capture_default_str();
  sub->add_option("--radius", f->radius, "Polygon circumradius; spacing of line, v and grid [m]")
      ->capture_default_str();
  sub->add_option("--topology", f->topology,
                  "ring (i hears i-1) | bidirectional-ring | knn:K (nearest offsets) | star")
      ->capture_default_str();
  sub->add_option("--chords", f->chords,
                  "Extra edges across the ring: drone r also hears drone r + n/2")
      ->capture_default_str();
  sub->add_option("--informed", f->informed, "Drones that know xi*, e.g. 1,3 (1-based)")
      ->capture_default_str();
  sub->add_option("--seed", f->seed, "Seed of the initial states (SplitMix64)")
      ->capture_default_str();
  sub->add_option("--start", f->start, "X,Y: centre of the initial scatter [m]")
      ->capture_default_str();
  sub->add_option("--spread", f->spread, "Half-width of the initial scatter square [m]")
      ->capture_default_str();
  sub->add_option("--assign", f->assign,
                  "index: drone i takes the i-th start drawn | optimal: starts handed to the slots "
                  "by least total squared distance")
      ->check(CLI::IsMember({"index", "optimal"}))
      ->capture_default_str();
  sub->add_option("--target-speed", f->target_speed, "|xi*| [m/s]")->capture_default_str();
  sub->add_option("--target-heading", f->target_heading, "Heading of xi* [degrees]")
      ->capture_default_str();
  sub->add_option("--gains", f->gains, "k1,k2,k3,k4")->capture_default_str();
  sub->add_option("--delay", f->delay, "none | const:T | sin2:PEAK[:RATE] | random:PEAK:RATE:SEED")
      ->capture_default_str();
  sub->add_option("--delay-rate-bound", f->delay_rate_bound,
                  "d of Theorem 1: a bound on |tau'|, 0 <= d < 1")
      ->capture_default_str();
  sub->add_option(
         "--safety-filter", f->safety_filter,
         "on|off: the barrier filter that keeps the drones apart (formation/safety_filter)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  sub->add_option(
      "--reserve", f->reserve,
      "Reserve drones, inactive until they join, e.g. \"d99 d100\" (formation/reserve)");
  sub->add_option("--informed-backup", f->informed_backup,
                  "Drones that take the informed role, in order, when no informed drone is left "
                  "(formation/informed_backup)");
  sub->add_option("--reform", f->reform,
                  "keep (failures leave gaps) or SHAPE SIZE re-formed at every failure and join, "
                  "e.g. \"polygon 150\" (formation/reform)");
  sub->add_option("--events", f->events,
                  "The event schedule \"TIME fail NAME; TIME join NAME; ...\" "
                  "(formation/events, docs/events.md)");
  sub->add_option("--name", f->name, "Model name (default: shape and n, e.g. polygon5)");
  sub->add_option("--out", f->out, "Fleet file to write (.xml)")->required();
  commands.Add(sub, [f] {
    const GeneratorOptions options = ToOptions(*f);
    CheckOutputPaths({{f->out, "--out"}});
    FleetSpec spec = GenerateFleetSpec(options);
    spec.command = CommandLine(options, f->out);
    const std::string xml = FleetXml(spec);
    // The generator's promise: what it writes passes the loader. A failure here is our bug.
    Fleet fleet;
    try {
      fleet = FleetFromModel(CompileMjcfString(xml, f->out), f->out);
    } catch (const InputError& error) {
      // The event fields are the user's text, checked by the loader: name the flag.
      const std::string message = error.what();
      for (const auto& [field, flag] :
           {std::pair{"formation/reserve", "--reserve"},
            std::pair{"formation/informed_backup", "--informed-backup"},
            std::pair{"formation/reform", "--reform"}, std::pair{"formation/events", "--events"}}) {
        if (message.find(field) != std::string::npos) throw InputError(flag + (": " + message));
      }
      throw std::logic_error(std::string("the generated fleet does not validate: ") + error.what());
    }
    // The fleet includes the standard drone: drone.xml goes beside it (kept if identical).
    WriteFleetWithStandardDrone(f->out, xml, "--out");
    PrintGenerateReport(f->out, fleet, options, std::cout);
    return kExitOk;
  });
}

}  // namespace formation::cli
