// A plugin's number option used as an integer (here Integrate's OverTime) with a value
// beyond the int range (found by fuzz_views: UBSan, the conversion of 2.3e54 to int):
// an error naming the plugin and the option, for every such option of every plugin.
View "v" { SP(0,0,0){1}; };
Plugin(Integrate).OverTime = 2.33333e54;
Plugin(Integrate).Run;
// expect error line 6, column 1: Plugin(Integrate): option OverTime = 2.33333e+54 is not an integer of the int range
