lc = 0.1; b = 3; a[] = {1, 2.5, 1e-20}; s = "hello"; t[] = Str("x", "y"); Z = 1/3;
Point(1) = {0,0,0,lc}; 
