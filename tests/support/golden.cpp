#include "support/golden.h"

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/diagnostic.h"
#include "io/image_io.h"

namespace mm::test {

namespace fs = std::filesystem;

namespace {

// Environment overrides exist so the golden machinery can itself be tested in a temporary
// directory without touching the real references.
fs::path golden_dir() {
  if (const char* d = std::getenv("MM_GOLDEN_DIR"); d && *d) return d;
  return fs::path(MM_TEST_DATA_DIR) / "golden_data";
}

fs::path failure_dir() {
  if (const char* d = std::getenv("MM_GOLDEN_FAILURE_DIR"); d && *d) return d;
  return fs::path(MM_BINARY_DIR) / "golden_failures";
}

bool update_mode() {
  const char* v = std::getenv("MM_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

// Names become file names: keep them simple so a typo cannot write outside golden_data.
bool valid_name(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.find("..") != std::string::npos) return false;
  for (char c : name) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == '.' || c == '/';
    if (!ok) return false;
  }
  return true;
}

std::string current_test() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) return "";
  return std::string(info->test_suite_name()) + "." + info->name();
}

std::string how_to_update() {
  std::string filter = current_test();
  return "create or refresh it with: MM_UPDATE_GOLDENS=1 <test binary>" +
         (filter.empty() ? std::string() : " --gtest_filter=" + filter) +
         "  (or scripts/update_goldens.sh for all tests), then review and commit " +
         "tests/golden_data/";
}

// Writes the candidate (and a difference image) for inspection; returns a note for the message.
std::string write_failure_images(const std::string& name, const Image& img, const Image* ref) {
  std::string flat = name;
  for (char& c : flat)
    if (c == '/') c = '_';
  const fs::path dir = failure_dir();
  const fs::path actual = dir / (flat + "_actual.png");
  std::string note;
  try {
    write_image(actual, img);
    note = "\n  candidate: " + actual.string();
    if (ref) {
      const fs::path diff = dir / (flat + "_diff.png");
      write_image(diff, difference_image(img, *ref));
      note += "\n  difference (x10): " + diff.string();
    }
  } catch (const UserError& e) {
    note = "\n  (could not write the failure images: " + e.diagnostic().to_string() + ")";
  }
  return note;
}

}  // namespace

void expect_golden(const std::string& name, const Image& img, const DiffThresholds& t) {
  if (!valid_name(name)) {
    ADD_FAILURE() << "invalid golden name '" << name
                  << "' (letters, digits, _ - . / only; no '..', not absolute)";
    return;
  }
  if (img.empty()) {
    ADD_FAILURE() << "golden '" << name << "': the candidate image is empty";
    return;
  }
  const fs::path ref_path = golden_dir() / (name + ".exr");
  if (update_mode()) {
    try {
      write_image(ref_path, img);
    } catch (const UserError& e) {
      ADD_FAILURE() << "golden '" << name
                    << "': cannot write the reference: " << e.diagnostic().to_string();
      return;
    }
    // Reported as skipped: a test that just wrote its reference has not been checked.
    GTEST_SKIP() << "golden '" << name << "' written to " << ref_path.string() << " (not compared)";
  }
  std::error_code ec;
  if (!fs::exists(ref_path, ec)) {
    const std::string note = write_failure_images(name, img, nullptr);
    ADD_FAILURE() << "golden reference " << ref_path.string() << " is missing; " << how_to_update()
                  << note;
    return;
  }
  Image ref;
  try {
    ref = read_image(ref_path);
  } catch (const UserError& e) {
    ADD_FAILURE() << "golden '" << name
                  << "': cannot read the reference: " << e.diagnostic().to_string() << "; "
                  << how_to_update();
    return;
  }
  const DiffResult r = diff_images(img, ref, t);
  if (r.passed) return;
  const std::string note = write_failure_images(name, img, &ref);
  ADD_FAILURE() << "golden '" << name << "' does not match " << ref_path.string() << ": "
                << r.summary() << note << "\n  if the change is intended, " << how_to_update();
}

}  // namespace mm::test
