"""The `manualplan` command line: argument parsing and output formats only."""
