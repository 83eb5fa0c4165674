// PolarSphere needs a centre and a point on the sphere.
Point(1) = {0, 0, 0};
PolarSphere(1) = {1};              // expect error line 3, column 1: PolarSphere 1 needs 2 points (centre, point on the sphere), not 1
