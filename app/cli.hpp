#pragma once
// The `velarium` command line: run, check, bench, validate, --version.
namespace velarium::app {
int runCommandLine(int argc, char** argv);
}
