// A library of macros, included from anywhere (helper for include/*.geo).
Function libArea
  area = width * height;
Return
libLoaded = 1;
Include "_more.geo";
