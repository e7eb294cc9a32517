// Reader for the QPS format (MPS extended with a QUADOBJ/QMATRIX section), as the Maros–Meszaros convex QP
// test set uses it.
//
// Conventions (documented, since the format leaves some of them open):
// - The first N row is the objective; later N rows are free rows and are dropped.
// - An RHS entry on the objective row is minus the objective's constant term.
// - RANGES: for an E row with range R the row is [b, b+|R|] when R > 0 and [b-|R|, b] when R < 0;
//   an L row becomes [b-|R|, b], a G row [b, b+|R|].
// - BOUNDS: default 0 ≤ x < ∞. UP with a negative value on a variable whose lower bound is still the default
//   0 sets the lower bound to -∞ (the classic MPS rule). UP 0 with no LO keeps the lower bound 0, so the
//   variable is fixed at 0. MI sets only the lower bound to -∞, PL only the upper bound to +∞.
//   BV, LI, UI, SC (integer or semicontinuous) are rejected: the reference solver is for convex QPs.
// - QUADOBJ / QSECTION list the lower triangle: each off-diagonal entry is mirrored. QMATRIX lists the
//   whole matrix and is taken as given. Explicit zeros are kept out of the matrix.
// - Fields are whitespace separated; a line whose tokens do not fit is read again by the fixed MPS columns
//   (2-3, 5-12, 15-22, 25-36, 40-47, 50-61), which is how names containing spaces are written.
// - A blank RHS, RANGES or BOUNDS set name is allowed. Only the first set of each section is used.
#pragma once

#include <stdexcept>
#include <string>

#include "magmpc/reference/qp_problem.h"

namespace magmpc::reference {

/// A malformed QPS file. what() is "FILE:LINE: error: message".
class QpsError : public std::runtime_error {
public:
    QpsError(const std::string& file, int line, const std::string& message);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& message() const { return message_; }

private:
    std::string file_;
    int line_;
    std::string message_;
};

/// Reads a QPS file. Throws QpsError on an unreadable or malformed file.
QpProblem read_qps_file(const std::string& path);

/// Reads QPS text; `source_name` is used in error messages.
QpProblem read_qps_string(const std::string& text, const std::string& source_name = "<string>");

}  // namespace magmpc::reference
