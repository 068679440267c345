// A 40 x 80 mm rectangle drawn with gmsh (tests/core/test_loads.cpp): the same specimen as
// [specimen] width = 0.04, height = 0.08, so both must report the same stress and strain.
Point(1) = {0, 0, 0};
Point(2) = {0.04, 0, 0};
Point(3) = {0.04, 0.08, 0};
Point(4) = {0, 0.08, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
