#include "core/parse.hpp"

#include <charconv>
#include <cmath>
#include <fstream>

namespace roadfuse {

std::string_view trim(std::string_view s) {
    const auto ws = " \t\r\n";
    const auto b = s.find_first_not_of(ws);
    if (b == std::string_view::npos) return {};
    const auto e = s.find_last_not_of(ws);
    return s.substr(b, e - b + 1);
}

double parse_finite(std::string_view text, const SourceLocation& where) {
    const std::string_view t = trim(text);
    double value = 0.0;
    const char* first = t.data();
    const char* last = t.data() + t.size();
    if (!t.empty() && *first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (t.empty() || ec != std::errc() || ptr != last) {
        throw InputError(where, "'" + std::string(t) + "' is not a number" +
                                    (where.key.empty() ? "" : " (" + where.key + ")"));
    }
    if (!std::isfinite(value)) {
        throw InputError(where, "'" + std::string(t) + "' is not a finite number" +
                                    (where.key.empty() ? "" : " (" + where.key + ")"));
    }
    return value;
}

int CsvTable::column(std::string_view name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name) return static_cast<int>(i);
    return -1;
}

int CsvTable::require_column(std::string_view name) const {
    const int c = column(name);
    if (c < 0) {
        throw InputError({file, 1, std::string(name)},
                         "missing column '" + std::string(name) + "'");
    }
    return c;
}

double CsvTable::number(std::size_t row, int col) const {
    return parse_finite(rows.at(row).at(col), {file, row_lines.at(row), columns.at(col)});
}

namespace {
std::vector<std::string> split_cells(std::string_view line) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        cells.emplace_back(trim(line.substr(start, comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return cells;
}
}  // namespace

CsvTable read_csv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError({path, std::nullopt, ""}, "cannot open file");
    CsvTable t;
    t.file = path;
    std::string line;
    long line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        const std::string_view v = trim(line);
        if (v.empty() || v.front() == '#') continue;
        auto cells = split_cells(v);
        if (t.columns.empty()) {
            t.columns = std::move(cells);
            continue;
        }
        if (cells.size() != t.columns.size()) {
            throw InputError({path, line_no, ""},
                             "row has " + std::to_string(cells.size()) + " cells, header has " +
                                 std::to_string(t.columns.size()));
        }
        t.rows.push_back(std::move(cells));
        t.row_lines.push_back(line_no);
    }
    if (t.columns.empty()) throw InputError({path, std::nullopt, ""}, "empty CSV file");
    return t;
}

}  // namespace roadfuse
