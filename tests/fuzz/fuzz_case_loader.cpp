// libFuzzer harness of the case loader (docs/fuzzing.md). Any input must either load or be
// refused with the project's own errors; anything else escaping, a crash, a sanitizer report or
// a hang is a finding. A loaded case must also survive its own round trip: to_toml's text loads
// again, and gives the same text (io/case_toml.hpp promises "loading this text gives back the
// same Case").
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "core/errors.hpp"
#include "io/case_toml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pdp::Case kase;
  try {
    kase = pdp::parse_case(text, "fuzz.toml");
    (void)pdp::case_warnings(kase);
  } catch (const pdp::CaseFileError&) {
    return 0;
  } catch (const pdp::CaseError&) {
    return 0;
  }
  // Outside the try: an error here is a finding, and reaches libFuzzer as an uncaught exception.
  const std::string written = pdp::to_toml(kase);
  const std::string again = pdp::to_toml(pdp::parse_case(written, "fuzz-roundtrip.toml"));
  if (again != written) {
    std::cerr << "round trip changed the case:\n--- first\n" << written << "--- second\n" << again;
    std::abort();
  }
  return 0;
}
