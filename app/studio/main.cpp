// edmc-studio: viewer and encoder GUI for dynamic meshes (docs/studio.md).
#include "app/studio/studio_main.h"

int main(int argc, char** argv) { return edmc::studio::StudioMain(argc, argv); }
