// Unit tests of sph::SelectionTable: selection by name, and the one-line error for a wrong name.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/dictionary.h"
#include "core/errors.h"
#include "core/selectionTable.h"

namespace {

struct Shape {
  virtual ~Shape() = default;
  virtual double size() const = 0;
};
struct Box : Shape {
  explicit Box(double s) : s_(s) {}
  double size() const override { return s_; }
  double s_;
};
struct Sphere : Shape {
  explicit Sphere(double r) : r_(r) {}
  double size() const override { return 2.0 * r_; }
  double r_;
};

using ShapeTable = sph::SelectionTable<std::unique_ptr<Shape>, double>;

ShapeTable shapes() {
  ShapeTable table("shape type");
  table.add("box", [](double s) { return std::make_unique<Box>(s); })
      .add("sphere", [](double r) { return std::make_unique<Sphere>(r); });
  return table;
}

TEST(SelectionTable, SelectsTheFactoryOfTheName) {
  const auto dict = sph::Dictionary::parse("type: sphere\n", "shapes");
  const auto shape = shapes().select(dict.text("type"), dict, "type", 1.5);
  EXPECT_DOUBLE_EQ(shape->size(), 3.0);
  EXPECT_EQ(shapes().names(), (std::vector<std::string>{"box", "sphere"}));
  EXPECT_TRUE(shapes().contains("box"));
  EXPECT_FALSE(shapes().contains("cone"));
}

TEST(SelectionTable, AnUnknownNameIsOneLineNamingFileKeyAndTheKnownNames) {
  const auto dict = sph::Dictionary::parse("size: 1\ntype: spere\n", "constant/shapes");
  try {
    shapes().select(dict.text("type"), dict, "type", 1.0);
    FAIL() << "no error";
  } catch (const sph::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "constant/shapes:2: type: unknown shape type 'spere', did you mean 'sphere'? "
              "(known: box, sphere)");
  }
}

}  // namespace
