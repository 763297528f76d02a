// Preloaded into the app the GUI tests run, in ASan builds (tests/CMakeLists.txt): dlclose does nothing, so shared
// objects stay mapped until the process exits. The tests run the app with it (tests/support/gui_pixels.h, appCommand).
//
// Why: a shared object the app loads at run time (the OpenGL driver stack, Mesa through libglvnd) is unloaded before
// the process exits, and blocks it allocated are then referenced only from its unmapped data. LeakSanitizer, which
// looks for leaks at exit, finds them unreferenced and reports them (112 bytes in 2 callocs on this machine, with
// return addresses outside any loaded object, so no suppression can name them), and the app exits 1. With dlclose a
// no-op the same run reports nothing, and leaks in the app's own code are still reported.
//
// Built without sanitizers, like the C library whose dlclose it stands in for.
extern "C" int dlclose(void* /*handle*/) {
  return 0;
}
