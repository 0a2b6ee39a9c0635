#pragma once
// SIGINT and SIGTERM for long batches: the first one is recorded and the work stops at the next
// frame boundary (finishing or discarding what is in flight); a second one of either ends the
// process at once with the default action.
namespace facet {

void install_interrupt_handlers();
// The signal received (SIGINT, SIGTERM), or 0.
int interrupt_signal();

}  // namespace facet
