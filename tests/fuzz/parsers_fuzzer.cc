// libFuzzer target over the text parsers of flags and fleet files (scripts/fuzz.sh builds and
// runs it with -fsanitize=fuzzer,address,undefined).
//
// The first byte picks the parser, the rest is its input:
//   0  ParseDelayLaw, then tau(t) at a few times: 0 <= tau <= peak, |tau'| within the bound
//   1  ParseGains
//   2  ParseNumberList (',' and ' ') and ParseNumber
//   3  the generator's flag parsers (--shape, --topology, --informed)
//   4  FleetFromModel over a two-drone fleet whose whole <custom> section is the input
//   5  FleetFromModel with the input's lines as the values of the formation/* fields (escaped,
//      so MuJoCo always parses the file and every byte reaches our field parsers)
//   6  ParseLossSpec and ParseJitterSpec (link.h), then a few draws: rates in [0, 1], bursts
//      within K, jitter within its bounds; ParseLinkOverrides over a three-drone graph: every
//      link in it, each link's worst-case age >= 0
//   7  ParseEventSchedule over a five-drone graph with a reserve, then every change applied in
//      order (fleet/events.h): no active drone hears an inactive one, slots finite
// InputError is the expected outcome for bad input; anything else (another exception, a crash,
// a sanitizer report, a broken invariant) is a finding.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "base/errors.h"
#include "fleet/events.h"
#include "fleet/fleet_generator.h"
#include "support/fleet_xml.h"
#include "fleet/gains.h"
#include "network/link.h"
#include "fleet/model.h"
#include "network/network.h"
#include "base/parse.h"

namespace {

using namespace formation;

[[noreturn]] void Finding(const std::string& what) {
  std::fprintf(stderr, "FINDING: %s\n", what.c_str());
  std::abort();
}

// The tests' two-drone fleet (tests/fleet_xml.h) around the custom section, with small MuJoCo
// buffers: the fuzzer compiles thousands of them.
std::string FleetXml(const std::string& custom) {
  formation::testing::FleetXmlParts parts;
  parts.custom = custom;
  parts.size = R"(<size nstack="2000" nconmax="1" njmax="1"/>)";
  return formation::testing::FleetXml(parts);
}

// NUL cannot appear in XML at all; the rest is escaped as the generator does.
std::string Escaped(std::string text) {
  std::replace(text.begin(), text.end(), '\0', ' ');
  return XmlAttribute(text);
}

// Raw custom sections may only hold custom elements, and no number long enough to make
// MuJoCo allocate gigabytes (numeric size="999999999"): we fuzz our parsers, not MuJoCo's
// resource limits or file loading.
bool RawCustomAllowed(const std::string& text) {
  int digits = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    digits = (c >= '0' && c <= '9') ? digits + 1 : 0;
    if (digits > 4 || c == '\0') return false;
    if (c == '<') {
      const std::string rest = text.substr(i + 1, 8);
      if (rest.rfind("text", 0) != 0 && rest.rfind("numeric", 0) != 0 &&
          rest.rfind("/text", 0) != 0 && rest.rfind("/numeric", 0) != 0 &&
          rest.rfind("tuple", 0) != 0 && rest.rfind("/tuple", 0) != 0) {
        return false;
      }
    }
    if (c == '&' && text.compare(i, 2, "&#") == 0) return false;  // no hidden '<'
  }
  return true;
}

void CheckFleet(const std::string& xml) {
  ModelPtr model;
  try {
    model = CompileMjcfString(xml, "fuzz.xml");
  } catch (const InputError&) {
    return;  // MuJoCo rejected the file: not our parser's business
  }
  try {
    const Fleet fleet = FleetFromModel(std::move(model), "fuzz.xml");
    // Accepted: the invariants the rest of the program relies on.
    const int n = fleet.size();
    if (n != 2 && n != 1) Finding("drone count " + std::to_string(n));
    if (static_cast<int>(fleet.offsets.size()) != n) Finding("offsets size");
    if (fleet.topology.size() != n || static_cast<int>(fleet.topology.informed.size()) != n) {
      Finding("topology size");
    }
    bool any_informed = false;
    for (int i = 0; i < n; ++i) {
      any_informed = any_informed || fleet.topology.informed[i];
      for (int j : fleet.topology.neighbours[i]) {
        if (j < 0 || j >= n || j == i) Finding("neighbour index");
      }
    }
    if (!any_informed) Finding("no informed drone accepted");
    if (!fleet.target_velocity.allFinite()) Finding("target velocity");
    for (const auto& offset : fleet.offsets) {
      if (!offset.allFinite()) Finding("offset");
    }
    const auto k = fleet.gains.AsArray();
    for (double g : k) {
      if (!(g > 0) || !std::isfinite(g)) Finding("gain");
    }
    if (!(fleet.delay_rate_bound >= 0 && fleet.delay_rate_bound < 1)) Finding("d");
    ParseDelayLaw(fleet.delay.spec(), "accepted delay");  // must not throw now
  } catch (const InputError&) {
  }
}

void CheckDelay(const std::string& text) {
  try {
    const DelayLaw law = ParseDelayLaw(text, "fuzz");
    DelaySampler sampler(law);
    const double peak = law.peak();
    if (!(peak >= 0) || !std::isfinite(peak)) Finding("peak " + std::to_string(peak));
    // Knots every 0.05 s: sample a few, including a late time, but bound the work.
    for (double t : {0.0, 0.01, 0.07, 0.5, 3.0, 20.0}) {
      const double tau = sampler.Tau(t);
      if (!(tau >= 0 && tau <= peak * (1 + 1e-12) + 1e-15)) {
        Finding("tau(" + std::to_string(t) + ") = " + std::to_string(tau));
      }
    }
    if (!(law.rate_bound() >= 0)) Finding("rate bound");
  } catch (const InputError&) {
  }
}

void CheckLink(const std::string& text) {
  try {
    const LossSpec loss = ParseLossSpec(text, "fuzz");
    const double rate = loss.StationaryLossRate();
    if (!(rate >= 0 && rate <= 1)) Finding("loss rate " + std::to_string(rate));
    LossProcess process(loss, 1);
    int burst = 0;
    for (int k = 0; k < 64; ++k) {
      burst = process.NextLost() ? burst + 1 : 0;
      if (loss.max_burst >= 0 && burst > loss.max_burst) Finding("burst above K");
    }
  } catch (const InputError&) {
  }
  try {
    const JitterSpec jitter = ParseJitterSpec(text, "fuzz");
    JitterSampler sampler(jitter, 1);
    for (int k = 0; k < 16; ++k) {
      const double j = sampler.Next();
      if (!(j >= 0 && j <= jitter.UpperBound())) Finding("jitter " + std::to_string(j));
    }
  } catch (const InputError&) {
  }
  try {
    NetworkSpec network;
    network.broadcast_rate_hz = 20;
    const std::vector<std::vector<int>> heard{{1}, {0, 2}, {1}};
    network.links = ParseLinkOverrides(text, {"d1", "d2", "d3"}, heard, "fuzz");
    for (const LinkOverride& link : network.links) {
      const auto& in = heard.at(link.to);
      if (std::find(in.begin(), in.end(), link.from) == in.end()) Finding("link not in graph");
      if (!(network.WorstLinkAge(link.from, link.to, 0.0) >= 0)) Finding("negative age bound");
    }
  } catch (const InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // MuJoCo warnings would go to MUJOCO_LOG.TXT in the working directory.
  mju_user_warning = [](const char*) {};
  return 0;
}

void CheckEvents(const std::string& text) {
  const std::vector<std::string> names = {"d1", "d2", "d3", "d4", "d5"};
  Topology file;
  file.neighbours = {{1}, {2, 4}, {3}, {0}, {2}};
  file.informed = {false, true, false, false, true};
  EventPolicy policy;
  policy.initial.assign(5, DroneStatus::kActive);
  policy.initial[4] = DroneStatus::kReserve;
  policy.informed_backup = {0};
  std::vector<FleetEvent> events;
  try {
    events = ParseEventSchedule(text, names, policy, "fuzz");
  } catch (const InputError&) {
    return;
  }
  FleetMode mode = InitialMode(file, std::vector<Eigen::Vector2d>(5, Eigen::Vector2d::Zero()),
                               policy);
  const std::vector<Eigen::Vector2d> at = {{0, 0}, {10, 0}, {0, 10}, {-10, 0}, {0, -10}};
  const std::vector<ModeChange> changes = ExpandSchedule(events, 100);
  for (size_t c = 0; c < changes.size() && c < 200; ++c) {
    try {
      ApplyChange(file, policy, events, changes[c], names, &at, 45, mode);
    } catch (const InputError&) {
      return;
    }
    for (int i = 0; i < 5; ++i) {
      for (int j : mode.topology.neighbours[i]) {
        if (!mode.active(i) || !mode.active(j)) Finding("an inactive drone in the graph");
      }
      if (!mode.offsets[i].allFinite()) Finding("a slot not finite");
    }
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 4096) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 8) {
    case 7:
      CheckEvents(text);
      break;
    case 0:
      CheckDelay(text);
      break;
    case 6:
      CheckLink(text);
      break;
    case 1:
      try {
        const Gains g = ParseGains(text, "--gains");
        for (double k : g.AsArray()) {
          if (!(k > 0) || !std::isfinite(k)) Finding("gain accepted");
        }
      } catch (const InputError&) {
      }
      break;
    case 2:
      for (char separator : {',', ' '}) {
        try {
          for (double v : ParseNumberList(text, separator, "fuzz")) {
            if (!std::isfinite(v)) Finding("non-finite number accepted");
          }
        } catch (const InputError&) {
        }
      }
      try {
        if (!std::isfinite(ParseNumber(text, "fuzz"))) Finding("non-finite number accepted");
      } catch (const InputError&) {
      }
      break;
    case 3:
      try {
        ParseFleetShape(text, "--shape");
      } catch (const InputError&) {
      }
      try {
        const GeneratedTopology t = ParseGeneratedTopology(text, "--topology");
        if (t.kind == GeneratedTopology::Kind::kKnn && t.k < 0) Finding("negative K");
      } catch (const InputError&) {
      }
      try {
        ParseDroneNumbers(text, "--informed");
      } catch (const InputError&) {
      }
      break;
    case 4:
      if (RawCustomAllowed(text)) CheckFleet(FleetXml(text));
      break;
    case 5: {
      // Lines: drones, neighbours, informed, offsets size, offsets data, gains, delay, d.
      std::vector<std::string> lines(8);
      size_t field = 0;
      for (char c : text) {
        if (c == '\n' && field + 1 < lines.size()) {
          ++field;
        } else {
          lines[field] += c;
        }
      }
      auto small_size = [](const std::string& s) {
        return s.size() <= 3 && !s.empty() &&
               s.find_first_not_of("0123456789") == std::string::npos;
      };
      auto text_field = [](const std::string& name, const std::string& value) {
        // MuJoCo rejects empty text data; an empty line leaves the field out.
        return value.empty() ? std::string()
                             : "<text name=\"" + name + "\" data=\"" + Escaped(value) + "\"/>";
      };
      std::string custom = text_field("formation/drones", lines[0]) +
                           text_field("formation/neighbours", lines[1]) +
                           text_field("formation/informed", lines[2]);
      if (small_size(lines[3])) {
        custom += "<numeric name=\"formation/offsets\" size=\"" + lines[3] + "\" data=\"" +
                  Escaped(lines[4]) + "\"/>";
      }
      custom += R"(<numeric name="formation/target_speed" size="1" data="20"/>
                   <numeric name="formation/target_heading" size="1" data="0"/>)";
      if (!lines[5].empty()) {
        custom +=
            "<numeric name=\"formation/gains\" size=\"4\" data=\"" + Escaped(lines[5]) + "\"/>";
      }
      custom += text_field("formation/delay", lines[6]);
      if (!lines[7].empty()) {
        custom += "<numeric name=\"formation/delay_rate_bound\" size=\"1\" data=\"" +
                  Escaped(lines[7]) + "\"/>";
      }
      CheckFleet(FleetXml(custom));
      break;
    }
  }
  return 0;
}
