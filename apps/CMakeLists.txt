# apps/: command-line programs. Each apps/<name>/main.cpp... see below.
