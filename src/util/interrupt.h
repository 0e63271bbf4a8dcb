#pragma once
// Ctrl-C handling for long commands: the first SIGINT/SIGTERM sets a flag that loops poll so they
// can save and stop cleanly; a second one exits at once.
namespace pcmdm {
void install_interrupt_handler();
bool interrupted();
void reset_interrupted();  // for tests
}  // namespace pcmdm
