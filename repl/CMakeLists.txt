# repl: the interactive session (line editing, multi-line input, completion).
geovm_module(repl DEPS common lang vm stdlib edit)
