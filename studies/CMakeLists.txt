# Studies are driven by scripts and parameter files; nothing to compile yet.
