# repl: the interactive session (line editing, multi-line input, completion).
add_library(repl INTERFACE)
target_link_libraries(repl INTERFACE common lang vm stdlib)
