#pragma once
// Strict text-to-number conversion for user input: the whole field must be a finite number.
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace roadfuse {

/// Parses a finite double; throws InputError at `where` naming the text otherwise.
double parse_finite(std::string_view text, const SourceLocation& where);

/// Trims ASCII white space at both ends.
std::string_view trim(std::string_view s);

/// A CSV table with a header row. Cells are trimmed; '#' lines and blank lines are skipped.
struct CsvTable {
    std::string file;
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    std::vector<long> row_lines;  ///< 1-based file line of each row

    /// Index of `name`, or -1.
    int column(std::string_view name) const;
    /// Index of `name`; throws InputError naming the file and the missing column.
    int require_column(std::string_view name) const;
    /// The cell parsed as a finite number; throws naming file, line, column and text.
    double number(std::size_t row, int col) const;
};

/// Reads a CSV file (comma separated, no quoting of commas). Throws InputError when the file
/// cannot be read, is empty, or a row has the wrong number of cells.
CsvTable read_csv(const std::string& path);

}  // namespace roadfuse
