// Included by _shapes.geo, relative to it.
moreLoaded = 1;
