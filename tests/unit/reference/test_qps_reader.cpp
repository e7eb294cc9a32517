// QPS reader: one test per section and per quirk of the format, and malformed files with their line numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "magmpc/reference/qps_reader.h"

namespace {

using magmpc::reference::kInfinity;
using magmpc::reference::QpProblem;
using magmpc::reference::QpsError;
using magmpc::reference::read_qps_string;

/// A two-variable, two-row problem around which the tests vary one section at a time.
std::string make_qps(const std::string& rows, const std::string& columns, const std::string& rhs,
                     const std::string& ranges, const std::string& bounds, const std::string& quad) {
    return "NAME          TEST\nROWS\n" + rows + "COLUMNS\n" + columns + "RHS\n" + rhs + "RANGES\n" + ranges +
           "BOUNDS\n" + bounds + "QUADOBJ\n" + quad + "ENDATA\n";
}

const std::string kRows = " N  COST\n G  R1\n L  R2\n";
const std::string kColumns = "    X1        COST      1.0   R1        2.0\n    X1        R2        1.0\n"
                             "    X2        COST     -1.0   R2        3.0\n";

/// A line in the fixed MPS columns (fields start at columns 2, 5, 15, 25, 40, 50).
std::string fixed_line(const std::string& f1, const std::string& f2, const std::string& f3, const std::string& f4,
                       const std::string& f5 = "", const std::string& f6 = "") {
    std::string line(61, ' ');
    const std::string fields[] = {f1, f2, f3, f4, f5, f6};
    const std::size_t starts[] = {1, 4, 14, 24, 39, 49};
    for (int k = 0; k < 6; ++k) line.replace(starts[k], fields[k].size(), fields[k]);
    return line + "\n";
}

QpProblem parse(const std::string& text) { return read_qps_string(text, "test.qps"); }

/// Line number of the QpsError thrown by parsing `text` (or -1 when it parses).
int error_line(const std::string& text, std::string* message = nullptr) {
    try {
        parse(text);
    } catch (const QpsError& e) {
        if (message) *message = e.what();
        return e.line();
    }
    return -1;
}

TEST(QpsReader, RowsAndColumns) {
    const auto qp = parse(make_qps(kRows, kColumns, "", "", "", ""));
    ASSERT_EQ(qp.num_variables(), 2);
    ASSERT_EQ(qp.num_constraints(), 2);
    EXPECT_EQ(qp.name, "TEST");
    EXPECT_DOUBLE_EQ(qp.q[0], 1.0);
    EXPECT_DOUBLE_EQ(qp.q[1], -1.0);
    EXPECT_DOUBLE_EQ(qp.A.coeff(0, 0), 2.0);
    EXPECT_DOUBLE_EQ(qp.A.coeff(1, 0), 1.0);
    EXPECT_DOUBLE_EQ(qp.A.coeff(1, 1), 3.0);
    EXPECT_DOUBLE_EQ(qp.A.coeff(0, 1), 0.0);
    // G row: [0, ∞); L row: (-∞, 0] with the default RHS 0.
    EXPECT_EQ(qp.l[0], 0.0);
    EXPECT_EQ(qp.u[0], kInfinity);
    EXPECT_EQ(qp.l[1], -kInfinity);
    EXPECT_EQ(qp.u[1], 0.0);
    // Default bounds 0 ≤ x < ∞.
    EXPECT_EQ(qp.lb[0], 0.0);
    EXPECT_EQ(qp.ub[1], kInfinity);
}

TEST(QpsReader, ObjectiveRowNeedNotBeFirstAndLaterNRowsAreDropped) {
    const std::string rows = " E  R1\n N  COST\n N  FREE\n";
    const std::string cols = "    X1        R1        1.0   COST      5.0\n    X1        FREE      7.0\n";
    const auto qp = parse(make_qps(rows, cols, "    RHS       R1        4.0\n", "", "", ""));
    ASSERT_EQ(qp.num_constraints(), 1);
    EXPECT_DOUBLE_EQ(qp.q[0], 5.0);
    EXPECT_DOUBLE_EQ(qp.l[0], 4.0);
    EXPECT_DOUBLE_EQ(qp.u[0], 4.0);
}

TEST(QpsReader, RhsOnObjectiveRowIsMinusTheConstant) {
    const auto qp = parse(make_qps(kRows, kColumns, "    RHS       COST      10.0  R1        1.5\n", "", "", ""));
    EXPECT_DOUBLE_EQ(qp.c, -10.0);
    EXPECT_DOUBLE_EQ(qp.l[0], 1.5);
}

TEST(QpsReader, RangeSignRules) {
    const std::string rows = " N  COST\n E  EP\n E  EN\n L  LR\n G  GR\n";
    const std::string cols = "    X1        EP        1.0   EN        1.0\n    X1        LR        1.0   GR        1.0\n";
    const std::string rhs = "    RHS       EP        1.0   EN        1.0\n    RHS       LR        1.0   GR        1.0\n";
    const std::string ranges = "    RNG       EP        2.0   EN       -2.0\n    RNG       LR       -3.0   GR       -4.0\n";
    const auto qp = parse(make_qps(rows, cols, rhs, ranges, "", ""));
    EXPECT_DOUBLE_EQ(qp.l[0], 1.0);  // E, R > 0: [b, b + |R|]
    EXPECT_DOUBLE_EQ(qp.u[0], 3.0);
    EXPECT_DOUBLE_EQ(qp.l[1], -1.0);  // E, R < 0: [b - |R|, b]
    EXPECT_DOUBLE_EQ(qp.u[1], 1.0);
    EXPECT_DOUBLE_EQ(qp.l[2], -2.0);  // L: [b - |R|, b]
    EXPECT_DOUBLE_EQ(qp.u[2], 1.0);
    EXPECT_DOUBLE_EQ(qp.l[3], 1.0);  // G: [b, b + |R|]
    EXPECT_DOUBLE_EQ(qp.u[3], 5.0);
}

TEST(QpsReader, BoundTypes) {
    const std::string cols = "    X1        COST      1.0\n    X2        COST      1.0\n    X3        COST      1.0\n"
                             "    X4        COST      1.0\n    X5        COST      1.0\n    X6        COST      1.0\n";
    const std::string bounds = " UP BND       X1        4.0\n LO BND       X1       -1.0\n FX BND       X2        2.5\n"
                               " FR BND       X3\n MI BND       X4\n UP BND       X4        7.0\n"
                               " LO BND       X5        1.0\n PL BND       X5\n LO BND       X6        1e30\n";
    const auto qp = parse(make_qps(" N  COST\n", cols, "", "", bounds, ""));
    EXPECT_EQ(qp.lb[0], -1.0);
    EXPECT_EQ(qp.ub[0], 4.0);
    EXPECT_EQ(qp.lb[1], 2.5);
    EXPECT_EQ(qp.ub[1], 2.5);
    EXPECT_EQ(qp.lb[2], -kInfinity);
    EXPECT_EQ(qp.ub[2], kInfinity);
    EXPECT_EQ(qp.lb[3], -kInfinity);
    EXPECT_EQ(qp.ub[3], 7.0);
    EXPECT_EQ(qp.lb[4], 1.0);
    EXPECT_EQ(qp.ub[4], kInfinity);
    EXPECT_EQ(qp.lb[5], kInfinity);  // 1e30 reads as infinite (validate() then rejects the problem)
}

TEST(QpsReader, UpperBoundConventions) {
    const std::string cols = "    X1        COST      1.0\n    X2        COST      1.0\n    X3        COST      1.0\n";
    // Negative UP with the default lower bound: lower becomes -∞. UP 0 with no LO: fixed at 0.
    // Negative UP after an explicit LO: the LO stands.
    const std::string bounds = " UP BND       X1       -2.0\n UP BND       X2        0.0\n"
                               " LO BND       X3       -5.0\n UP BND       X3       -1.0\n";
    const auto qp = parse(make_qps(" N  COST\n", cols, "", "", bounds, ""));
    EXPECT_EQ(qp.lb[0], -kInfinity);
    EXPECT_EQ(qp.ub[0], -2.0);
    EXPECT_EQ(qp.lb[1], 0.0);
    EXPECT_EQ(qp.ub[1], 0.0);
    EXPECT_EQ(qp.lb[2], -5.0);
    EXPECT_EQ(qp.ub[2], -1.0);
}

TEST(QpsReader, IntegerBoundsAreRejected) {
    std::string message;
    const std::string text = make_qps(" N  COST\n", "    X1        COST      1.0\n", "", "", " BV BND       X1\n", "");
    EXPECT_EQ(error_line(text, &message), 9);
    EXPECT_NE(message.find("BV"), std::string::npos) << message;
}

TEST(QpsReader, QuadobjMirrorsOffDiagonalsAndDropsExplicitZeros) {
    const std::string quad = "    X1        X1        2.0\n    X1        X2       -1.0\n    X2        X2        0.0\n";
    const auto qp = parse(make_qps(kRows, kColumns, "", "", "", quad));
    EXPECT_DOUBLE_EQ(qp.P.coeff(0, 0), 2.0);
    EXPECT_DOUBLE_EQ(qp.P.coeff(0, 1), -1.0);
    EXPECT_DOUBLE_EQ(qp.P.coeff(1, 0), -1.0);
    EXPECT_EQ(qp.P.nonZeros(), 3);  // the explicit zero on (2,2) is not stored
}

TEST(QpsReader, QmatrixIsTakenAsGiven) {
    std::string text = make_qps(kRows, kColumns, "", "", "", "");
    text.replace(text.find("QUADOBJ"), 7, "QMATRIX");
    text.replace(text.find("ENDATA"), 6,
                 "    X1        X2        1.5\n    X2        X1        1.5\n    X2        X2        4.0\nENDATA");
    const auto qp = parse(text);
    EXPECT_DOUBLE_EQ(qp.P.coeff(0, 1), 1.5);
    EXPECT_DOUBLE_EQ(qp.P.coeff(1, 0), 1.5);
    EXPECT_DOUBLE_EQ(qp.P.coeff(1, 1), 4.0);
}

TEST(QpsReader, NamesWithSpacesUseFixedColumns) {
    // Fixed MPS fields: 2-3 type, 5-12 name 1, 15-22 name 2, 25-36 value, 40-47 name 3, 50-61 value.
    const std::string rows = " N  COST\n G  ROW ONE\n";
    const std::string cols = fixed_line("", "COL A", "COST", "1.0", "ROW ONE", "2.0");
    const std::string rhs = fixed_line("", "RHS SET", "ROW ONE", "3.0");
    const std::string bounds = fixed_line("UP", "BND SET", "COL A", "9.0");
    const std::string quad = fixed_line("", "COL A", "COL A", "4.0");
    const auto qp = parse(make_qps(rows, cols, rhs, "", bounds, quad));
    ASSERT_EQ(qp.num_variables(), 1);
    EXPECT_DOUBLE_EQ(qp.q[0], 1.0);
    EXPECT_DOUBLE_EQ(qp.A.coeff(0, 0), 2.0);
    EXPECT_DOUBLE_EQ(qp.l[0], 3.0);
    EXPECT_DOUBLE_EQ(qp.ub[0], 9.0);
    EXPECT_DOUBLE_EQ(qp.P.coeff(0, 0), 4.0);
}

TEST(QpsReader, BlankSetNames) {
    const std::string rhs = "    R1        2.0           R2        5.0\n";
    const std::string ranges = "    R2        1.0\n";
    const std::string bounds = " UP X1        3.0\n FR X2\n";
    const auto qp = parse(make_qps(kRows, kColumns, rhs, ranges, bounds, ""));
    EXPECT_DOUBLE_EQ(qp.l[0], 2.0);
    EXPECT_DOUBLE_EQ(qp.l[1], 4.0);
    EXPECT_DOUBLE_EQ(qp.u[1], 5.0);
    EXPECT_DOUBLE_EQ(qp.ub[0], 3.0);
    EXPECT_EQ(qp.lb[1], -kInfinity);
}

TEST(QpsReader, OnlyTheFirstRhsSetIsUsed) {
    const auto qp = parse(make_qps(kRows, kColumns, "    RHS1      R1        2.0\n    RHS2      R1        9.0\n", "", "", ""));
    EXPECT_DOUBLE_EQ(qp.l[0], 2.0);
}

TEST(QpsReader, CommentsAndBlankLinesAreIgnored) {
    std::string text = make_qps(kRows, kColumns, "", "", "", "");
    text.insert(text.find("COLUMNS"), "* a comment\n\n");
    EXPECT_EQ(parse(text).num_variables(), 2);
}

// ---- malformed files: each error names the right line ----

TEST(QpsReaderErrors, TruncatedFile) {
    std::string text = make_qps(kRows, kColumns, "", "", "", "");
    text.erase(text.find("RHS"));  // cut inside the file: no ENDATA
    std::string message;
    EXPECT_EQ(error_line(text, &message), 9);  // the last line read
    EXPECT_NE(message.find("ENDATA"), std::string::npos) << message;
    EXPECT_EQ(message.rfind("test.qps:9: error: ", 0), 0u) << message;
}

TEST(QpsReaderErrors, UnknownSection) {
    std::string text = make_qps(kRows, kColumns, "", "", "", "");
    text.insert(text.find("RHS"), "OBJSENSEX\n");
    std::string message;
    EXPECT_EQ(error_line(text, &message), 10);
    EXPECT_NE(message.find("unknown section"), std::string::npos) << message;
}

TEST(QpsReaderErrors, BadNumber) {
    const std::string cols = "    X1        COST      1.0\n    X1        R1        2.x\n";
    std::string message;
    EXPECT_EQ(error_line(make_qps(kRows, cols, "", "", "", ""), &message), 8);
    EXPECT_NE(message.find("2.x"), std::string::npos) << message;
}

TEST(QpsReaderErrors, UnknownRowName) {
    std::string message;
    EXPECT_EQ(error_line(make_qps(kRows, kColumns, "    RHS       R9        1.0\n", "", "", ""), &message), 11);
    EXPECT_NE(message.find("R9"), std::string::npos) << message;
}

TEST(QpsReaderErrors, UnknownRowType) {
    EXPECT_EQ(error_line(make_qps(" N  COST\n X  R1\n", "", "", "", "", "")), 4);
}

TEST(QpsReaderErrors, UnknownColumnInBounds) {
    EXPECT_EQ(error_line(make_qps(kRows, kColumns, "", "", " UP BND       X7        1.0\n", "")), 13);
}

TEST(QpsReaderErrors, MissingFile) {
    EXPECT_THROW(magmpc::reference::read_qps_file("/nonexistent/file.qps"), QpsError);
}

}  // namespace
