#include "taut/atlas/starts.hpp"

#include <gtest/gtest.h>

#include "support/shared_data.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/identify.hpp"

namespace taut::atlas {
namespace {

// A curve is its own start; a minimal stick knot (6 sticks, Rop_p in the thousands) is redrawn:
// 6 vertices per crossing, the same type, less than half the Rop_p (the 6-stick trefoil: 232 ->
// 65 at 18 vertices).
TEST(AtlasStarts, AStickPolygonIsRedrawnAndACurveIsItsOwnStart) {
  const geom::Link trefoil = catalog::builtin_curve("trefoil:60");
  EXPECT_EQ(atlas_start(trefoil).vertex_count(), 60);
  TAUT_REQUIRE_SHARED(file, "stick_knots_mit/mseq_knots_le10/3_1.txt");
  const geom::Link stick = io::read_curve_file(file);
  ASSERT_LT(stick.vertex_count(), kStickVertices);
  const geom::Link start = atlas_start(stick);
  EXPECT_EQ(start.vertex_count(), 18);
  EXPECT_TRUE(topology::same_type(topology::identify(stick), topology::identify(start)));
  EXPECT_LT(thickness::measure_thickness(start).ropelength, 0.5 * thickness::measure_thickness(stick).ropelength);
}

}  // namespace
}  // namespace taut::atlas
