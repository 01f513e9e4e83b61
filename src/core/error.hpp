#pragma once
// Error types shared by every module. The library never exits; the CLI maps these to exit
// codes: InputError -> 2 (bad input or usage), NumericalError -> 3 (the solver failed).
#include <optional>
#include <stdexcept>
#include <string>

namespace roadfuse {

/// Where a bad value came from: a file (and line, when the format has lines) and a key.
struct SourceLocation {
    std::string file;          ///< empty when the value came from the command line
    std::optional<long> line;  ///< 1-based
    std::string key;           ///< field, column or option name; may be empty
};

/// Bad user input: a malformed file, an impossible parameter, a missing field.
/// what() reads "FILE:LINE: message" (GNU style) where a file is known.
class InputError : public std::runtime_error {
public:
    InputError(SourceLocation where, const std::string& message);
    explicit InputError(const std::string& message);
    const SourceLocation& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    SourceLocation where_;
    std::string message_;
};

/// A numerical failure detected where it happened (NaN, divergence, particles lost).
/// The message names the step, time, particle and the parameters to reproduce the run.
class NumericalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// "FILE:LINE: " or "FILE: " or "" for a location.
std::string format_location(const SourceLocation& where);

}  // namespace roadfuse
