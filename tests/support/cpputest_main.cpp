// Entry point of every CppUTest executable in coopnav.
#include <CppUTest/CommandLineTestRunner.h>
#include <CppUTest/MemoryLeakWarningPlugin.h>

int main(int argc, char** argv) {
  // Leak checking is LeakSanitizer's job in the sanitizer build; CppUTest's
  // tracker would flag OpenCV's and Eigen's lazily created singletons.
  MemoryLeakWarningPlugin::turnOffNewDeleteOverloads();
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
