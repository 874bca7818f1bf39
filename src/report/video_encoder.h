#pragma once
// A film encoded by ffmpeg (Debian: ffmpeg): frames are piped raw to its standard input, and it writes
// H.264 in yuv420p inside an MP4 with its index first, which browsers play as it downloads.
//
//   VideoEncoder film("run/run.mp4", 640, 360, 25);
//   for (const Image& frame : frames)
//     if (!film.addFrame(frame)) break;     // ffmpeg missing or dead: no use drawing more
//   const VideoResult r = film.finish();    // run/run.mp4 exists only if r.written()
//
// ffmpeg writes "<path>.part" and the file is renamed to its final name only when ffmpeg exited with
// status 0, so an interrupted or failed film never looks complete. As with plots (report/plot.h), a
// film presents data already written: a missing or failing ffmpeg is reported in the result, never
// thrown.

#include <sys/types.h>

#include <string>

#include "render/image.h"

namespace ridersim::report {

/// Outcome of a film.
struct VideoResult {
  enum class Status {
    Written,      ///< the MP4 is at the requested path
    ToolMissing,  ///< ffmpeg could not be started (not installed, or not on PATH)
    ToolFailed,   ///< ffmpeg stopped reading, or exited with a non-zero status; no file is left
    Aborted,      ///< the caller stopped before finish() (e.g. an interrupt); no file is left
  };
  Status status = Status::Written;
  std::string message;  ///< empty when written; otherwise what happened and what to do, for the user
  int frames = 0;       ///< frames handed to ffmpeg

  bool written() const { return status == Status::Written; }
};

class VideoEncoder {
 public:
  /// Starts `executable` (a name looked up on PATH, or a path) encoding `width` x `height` frames
  /// (both even: yuv420p halves the colour resolution) at `fps` frames per second into `path`.
  VideoEncoder(std::string path, int width, int height, int fps, std::string executable = "ffmpeg");
  /// Aborts a film that was not finished: ffmpeg is killed and its partial file removed.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Whether ffmpeg is still taking frames.
  bool running() const { return pid_ > 0 && !failed_; }
  /// Hands one frame (of the size given) to ffmpeg; false if it is not running or stopped reading.
  bool addFrame(const render::Image& frame);
  /// Ends the input, waits for ffmpeg and, if it succeeded, renames the film into place. Throws
  /// IoError naming the film if that rename fails.
  VideoResult finish();
  /// Stops ffmpeg without a film; the result says `reason`.
  VideoResult abort(const std::string& reason);

 private:
  /// Waits for ffmpeg; returns its exit status, -1 if a signal ended it.
  int wait();
  /// The result after a failure, quoting ffmpeg's error output, with the partial files removed.
  VideoResult failure(const std::string& what);
  void removeTemporaries() const;

  std::string path_, executable_, errorLog_;
  int width_, height_;
  int input_ = -1;  ///< our end of ffmpeg's standard input
  pid_t pid_ = -1;
  bool failed_ = false;
  VideoResult result_;
};

}  // namespace ridersim::report
