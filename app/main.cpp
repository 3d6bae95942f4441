// The velarium command line: parses the sub-command and hands over to app/.
#include "app/cli.hpp"

int main(int argc, char** argv) { return velarium::app::runCommandLine(argc, argv); }
