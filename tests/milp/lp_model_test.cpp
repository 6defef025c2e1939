#include <catch2/catch.hpp>

#include "duet/milp/errors.h"
#include "duet/milp/lp_model.h"

using namespace duet::milp;

TEST_CASE("LpModel: columns, rows and activities", "[milp][model]") {
  LpModel m;
  m.row_lower = {-kInf, 1.0};
  m.row_upper = {4.0, 1.0};
  m.a.rows = 2;
  const int r01[] = {0, 1};
  const double v0[] = {1.0, 1.0};
  const double v1[] = {2.0, -1.0};
  m.addColumn(1.0, 0.0, kInf, r01, v0);
  m.addColumn(-1.0, -2.0, 2.0, r01, v1);
  REQUIRE(m.numCols() == 2);
  const int c01[] = {0, 1};
  const double w[] = {3.0, 5.0};
  m.addRow(0.0, 10.0, c01, w, "extra");
  REQUIRE(m.numRows() == 3);
  m.validate();
  const double x[] = {1.0, 2.0};
  auto ax = m.rowActivity(x);
  CHECK(ax[0] == 5.0);
  CHECK(ax[1] == -1.0);
  CHECK(ax[2] == 13.0);
  CHECK(m.objectiveValue(x) == -1.0);
  CHECK(m.rowName(2) == "extra");
  CHECK(m.rowName(0) == "R0");
  auto t = m.a.transposed();
  CHECK(t.rows == 2);
  CHECK(t.cols == 3);
  CHECK(t.nonzeros() == 6);
}

TEST_CASE("LpModel: validate rejects bad bounds", "[milp][model]") {
  LpModel m;
  m.addColumn(1.0, 2.0, 1.0, {}, {});
  CHECK_THROWS_AS(m.validate(), ModelError);
}
