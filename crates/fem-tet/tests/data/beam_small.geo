// Small cantilever 1 x 0.1 x 0.1 m for the MSH import test (Gmsh 4.8, TET10, MSH 4.1):
//   gmsh -3 beam_small.geo -format msh41 -o beam_small.msh
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1.0, 0.1, 0.1};
eps = 1e-6;
root() = Surface In BoundingBox{-eps, -eps, -eps, eps, 0.1+eps, 0.1+eps};
tip() = Surface In BoundingBox{1-eps, -eps, -eps, 1+eps, 0.1+eps, 0.1+eps};
Physical Surface("root") = {root()};
Physical Surface("tip") = {tip()};
Physical Volume("beam") = {1};
Mesh.CharacteristicLengthMin = 0.05;
Mesh.CharacteristicLengthMax = 0.05;
Mesh.ElementOrder = 2;
Mesh.RandomSeed = 1;
General.NumThreads = 1;
