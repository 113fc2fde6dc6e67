#pragma once
// Cells of the CSV files recur writes (schedule.csv, results.csv, the report's data files).
// The rule, also in docs/csv-files.md:
//
// - Numbers (steps, energies, sizes, times, probabilities, -1) are written as numbers and
//   never pass through csv_text: a spreadsheet must still read -1 as minus one.
// - Text cells (names, requirement lists, schedules, messages) go through csv_text. A text
//   cell that starts with = + - @ (a formula to a spreadsheet: CSV injection), a tab or a
//   carriage return gets a leading ' (OWASP's advice); so does one that starts with ', so that
//   the ' recur adds can always be told from one that belongs to the text. The cell is then
//   quoted ("...", "" inside) when it holds a comma, a double quote or a line break.
// - A reader undoes it with csv_text_value after unquoting: one leading ' goes when the next
//   character is one of those above. recur's schedule reader does that, so a schedule
//   written for a room named "=R1" reads back as "=R1".
#include <string>

namespace recur {

/// True when csv_text puts a ' before `text`: it starts with = + - @ tab CR or '.
bool csv_needs_guard(const std::string& text);

/// A text cell: neutralised, then quoted when needed (see above).
std::string csv_text(const std::string& text);

/// The text of an unquoted cell: csv_text's ' removed (one leading ' followed by = + - @ tab
/// CR or '); other cells unchanged.
std::string csv_text_value(const std::string& cell);

}  // namespace recur
