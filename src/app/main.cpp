#include "app/Cli.h"

int main(int argc, char** argv) { return railcar::app::runCli(argc, argv); }
