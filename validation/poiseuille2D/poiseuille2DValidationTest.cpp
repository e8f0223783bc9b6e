// Resolution study of plane Poiseuille flow (label validationFast, in CI): L/10, L/20, L/40 to
// t = 0.5 s (about 5 s on one core together). The error is first order in dx: it is the no-slip
// walls acting 0.14 dx inside the wall lines (tutorials/poiseuille2D/README.md), a uniform
// offset of about 4 x 0.14 dx / L of U. Each halving of dx must then bring the L2 error down by
// at least 2^0.8 = 1.74 (measured 1.84 and 1.93 at 0.5 s), at the developing time 0.1 s too
// (1.82, 1.91), and the wall offset read off the bias, delta = -bias L / 4, must stay within
// 0.08 to 0.2 dx at every resolution (measured 0.12, 0.13, 0.13 dx at 0.5 s, where the flow is
// not quite steady yet; 0.13-0.14 dx fitted to the steady profile): an offset that is a fixed
// fraction of dx is what makes the order one.
#include <array>

#include "poiseuille2D.h"

namespace sph::test {

TEST(Poiseuille2DValidation, ErrorIsFirstOrderInTheSpacing) {
  const std::array<int, 3> columns = {10, 20, 40};
  std::array<PoiseuilleErrors, 3> developing, settled;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const double dx = channelWidth / columns[k];
    Case c = runPoiseuille(fmt::format("poiseuille2D_L{}", columns[k]), dx, 0.5, 0.1);
    const DataTable table = velocityProfileTable(c);
    developing[k] = errorsAt(table, "0.1");
    settled[k] = errorsAt(table, "0.5");
    const double offset = -settled[k].bias * channelWidth / 4.0 / dx;
    std::cout << "dx = L/" << columns[k] << ": L2 at 0.1 s " << developing[k].l2 << ", at 0.5 s "
              << settled[k].l2 << " (bias " << settled[k].bias << ": walls " << offset
              << " dx inside)\n";
    EXPECT_GT(offset, 0.08) << "L/" << columns[k];
    EXPECT_LT(offset, 0.2) << "L/" << columns[k];
  }
  for (std::size_t k = 1; k < columns.size(); ++k) {
    std::cout << "order L/" << columns[k - 1] << " -> L/" << columns[k] << ": "
              << std::log2(developing[k - 1].l2 / developing[k].l2) << " at 0.1 s, "
              << std::log2(settled[k - 1].l2 / settled[k].l2) << " at 0.5 s\n";
    EXPECT_GT(developing[k - 1].l2 / developing[k].l2, std::pow(2.0, 0.8));
    EXPECT_GT(settled[k - 1].l2 / settled[k].l2, std::pow(2.0, 0.8));
  }
}

}  // namespace sph::test
