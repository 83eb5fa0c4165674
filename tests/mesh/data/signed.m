%  Matlab mesh
% signed, Created by Gmsh
% ASCII
clear msh;
msh.nbNod = 5;
msh.POS = [
0 0 0;
1 0 0;
1 1 0;
0 1 0;
0.5 0.5 0;
];
msh.MAX = max(msh.POS);
msh.MIN = min(msh.POS);
msh.LINES =[
 1 2 9
 2 3 9
 2 3 10
];
msh.TRIANGLES =[
 1 2 5 -7
 4 1 5 -7
 2 3 5 -7
 3 4 5 -7
 1 2 5 8
 4 1 5 8
 2 3 5 8
 3 4 5 8
];
