// The seed explorer's inputs from elsewhere: shard CSVs come back from other
// machines (Slurm, GNU parallel over ssh) and are merged; lengths and units
// are typed by users; mesh headers declare units. Every one answers with a
// WireMeshError or a value, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/length_unit.h"
#include "operations/seed_sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  (void)wm::declaredUnit(bytes);
  try {
    (void)wm::parseLengthIn(bytes.substr(0, 64), wm::LengthUnit::Millimetre, "fuzz");
  } catch (const wm::WireMeshError&) {
  }
  try {
    const auto rows = wm::parseSweepCsv(bytes, "fuzz.csv");
    (void)wm::mergeSweeps({rows, rows});  // the same part twice: refused, not crashed
  } catch (const wm::WireMeshError&) {
  }
  return 0;
}
