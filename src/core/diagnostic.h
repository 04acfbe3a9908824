#pragma once
// User-facing diagnostics and the two kinds of failure: a user error (bad input, reported with
// where it happened) and an internal error (a bug in multimat).
#include <stdexcept>
#include <string>
#include <vector>

namespace mm {

enum class Severity { Error, Warning, Note };

// Where a problem is: every part optional, printed as
// "FILE: graph G: node N: field F: message".
struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;
  std::string graph;
  std::string node;
  std::string field;
  std::string message;

  std::string to_string() const;
};

using Diagnostics = std::vector<Diagnostic>;

bool has_errors(const Diagnostics& d);
// All diagnostics, one per line.
std::string to_string(const Diagnostics& d);

// Thrown for bad input: carries a located diagnostic. Caught at the library boundary (CLI,
// engine per node) and reported; never a crash.
class UserError : public std::runtime_error {
 public:
  explicit UserError(Diagnostic d);
  UserError(std::string node, std::string field, std::string message);
  const Diagnostic& diagnostic() const { return diag_; }
  Diagnostic& diagnostic() { return diag_; }

 private:
  Diagnostic diag_;
};

// Adds location context to a UserError on its way up (only fills parts not set yet).
[[noreturn]] void rethrow_with(const UserError& e, const std::string& file,
                               const std::string& graph = {}, const std::string& node = {});

// A broken invariant inside multimat.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void internal_fail(const char* cond, const char* file, int line);

}  // namespace mm

#define MM_INTERNAL_ASSERT(cond)                                 \
  do {                                                           \
    if (!(cond)) ::mm::internal_fail(#cond, __FILE__, __LINE__); \
  } while (0)
