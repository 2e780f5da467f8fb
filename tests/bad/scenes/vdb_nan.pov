// tests/bad: density_file vdb with a grid with a NaN voxel: a parse error naming the file and the grid.
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { -1, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.2 rgb 1] }
    density { density_file vdb "nan.vdb" interpolate 1 } } } }
