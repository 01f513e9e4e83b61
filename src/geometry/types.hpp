#pragma once
// Plain 2D types shared by every caller of the geometry module (MPS scenes, photo measurement,
// `check`): points, rings and polygons with holes, in metres. CGAL stays inside the module.
#include <vector>

namespace roadfuse::geometry {

struct Point2 {
    double x;
    double y;
};

/// A closed ring (the last vertex joins the first; it is not repeated).
using Ring = std::vector<Point2>;

/// One connected piece of material: the outer ring counter-clockwise, holes clockwise.
struct PolygonWithHoles {
    Ring outer;
    std::vector<Ring> holes;
};

/// Any number of disjoint pieces.
using Region = std::vector<PolygonWithHoles>;

/// An axis-aligned box.
struct Box {
    double x_min;
    double y_min;
    double x_max;
    double y_max;
};

/// Signed area (positive for a counter-clockwise ring), shoelace formula.
double signed_area(const Ring& ring);

/// Area of a polygon with holes (outer minus holes, whatever the orientations).
double area(const PolygonWithHoles& p);

/// Total area of a region.
double area(const Region& r);

/// Bounding box of a region (all zero for an empty region).
Box bounding_box(const Region& r);

/// Even-odd point-in-ring test.
bool contains(const Ring& ring, Point2 p);

}  // namespace roadfuse::geometry
