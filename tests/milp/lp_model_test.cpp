#include <cstdint>
#include <utility>
#include <vector>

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

TEST_CASE("LpModel: addRow keeps every column's entries, new ones last (random, against a dense copy)",
          "[milp][model]") {
  std::uint64_t state = 12345;
  auto next = [&state](int bound) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((state >> 33) % static_cast<std::uint64_t>(bound));
  };
  for (int trial = 0; trial < 40; ++trial) {
    const int rows = 1 + next(6), cols = 1 + next(12);
    LpModel m;
    m.row_lower.assign(static_cast<std::size_t>(rows), -kInf);
    m.row_upper.assign(static_cast<std::size_t>(rows), kInf);
    m.a.rows = rows;
    // dense reference: per column, the (row, value) list in storage order
    std::vector<std::vector<std::pair<int, double>>> ref(static_cast<std::size_t>(cols));
    for (int j = 0; j < cols; ++j) {
      std::vector<int> r;
      std::vector<double> v;
      for (int i = 0; i < rows; ++i) {
        if (next(3) == 0) continue;
        r.push_back(i);
        v.push_back(1.0 + next(100));
        ref[static_cast<std::size_t>(j)].emplace_back(i, v.back());
      }
      m.addColumn(0.0, 0.0, 1.0, r, v);
    }
    for (int add = 0; add < 5; ++add) {
      const int i = m.numRows();
      std::vector<int> c;
      std::vector<double> v;
      for (int j = 0; j < cols; ++j) {
        if (next(2) == 0) continue;
        c.push_back(j);
        v.push_back(-1.0 - next(100));
      }
      // any order of the columns
      for (std::size_t k = c.size(); k > 1; --k) {
        const auto s = static_cast<std::size_t>(next(static_cast<int>(k)));
        std::swap(c[k - 1], c[s]);
        std::swap(v[k - 1], v[s]);
      }
      for (std::size_t k = 0; k < c.size(); ++k) ref[static_cast<std::size_t>(c[k])].emplace_back(i, v[k]);
      REQUIRE(m.addRow(-kInf, 0.0, c, v) == i);
    }
    m.validate();
    REQUIRE(m.a.start.size() == static_cast<std::size_t>(cols + 1));
    REQUIRE(m.a.rows == m.numRows());
    for (int j = 0; j < cols; ++j) {
      const auto& want = ref[static_cast<std::size_t>(j)];
      REQUIRE(m.a.start[j + 1] - m.a.start[j] == static_cast<int>(want.size()));
      for (std::size_t k = 0; k < want.size(); ++k) {
        CHECK(m.a.index[static_cast<std::size_t>(m.a.start[j]) + k] == want[k].first);
        CHECK(m.a.value[static_cast<std::size_t>(m.a.start[j]) + k] == want[k].second);
      }
    }
  }
}
