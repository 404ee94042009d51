// Something that watches the memory bus of the renderer's thread: the viewer's run control uses
// it to pause, step and pace the render, and to see where the last writes landed.
#pragma once

#include <cstdint>

namespace fb76 {

using ByteAddress = std::uint32_t;

class BusMonitor {
 public:
  virtual ~BusMonitor() = default;
  // Called on the writing thread before each word write is carried out, with its checked
  // address, the word it holds and the word it will hold (a byte write changes one lane). It
  // may block (a paused machine) or throw (a stopped one): the write then does not happen, so
  // nothing is ever half-written.
  virtual void before_write(ByteAddress address, std::uint16_t old_word, std::uint16_t new_word) = 0;
  // Called on the reading thread after each word read of the bus, with the word read.
  virtual void after_read(ByteAddress /*address*/, std::uint16_t /*word*/) {}

  // Runs of words (Memory::write_run, read_run: a device's auto-incremented transfers). A
  // monitor that no word of a run could concern on its own (nothing it watches would stop the
  // machine at one, or look at one) may take runs whole: takes_runs() says so, as things stand
  // when asked (on the writing thread, before the run), and before_write_run() then tells it of
  // a run of writes once, before its words are written; before_write and after_read are not
  // called for a run's words. By default every word is told.
  virtual bool takes_runs() const { return false; }
  virtual void before_write_run(ByteAddress /*first*/, std::size_t /*words*/) {}
};

}  // namespace fb76
