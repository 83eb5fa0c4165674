// Merged by merge/script.geo.
partValue = 17;
