//! Writing to stdout with errors instead of panics: `println!` panics when stdout is a closed
//! pipe (`cager info f.cager | head -c 1`) or a full device. [`outln!`] returns the error;
//! `main` ends quietly with status 0 on a closed pipe and reports any other failure.

use std::fmt;
use std::io::Write;

/// A failed write to stdout.
#[derive(Debug)]
pub struct StdoutError(pub std::io::Error);

impl StdoutError {
    /// True when the reader went away (a closed pipe): not worth an error message.
    pub fn is_closed_pipe(&self) -> bool {
        self.0.kind() == std::io::ErrorKind::BrokenPipe
    }
}

impl fmt::Display for StdoutError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // "No space left on device", without the " (os error 28)" the io error appends.
        let msg = self.0.to_string();
        let msg = match (msg.rfind(" (os error "), self.0.raw_os_error()) {
            (Some(at), Some(_)) => &msg[..at],
            _ => &msg,
        };
        write!(f, "writing to stdout: {msg}")
    }
}

impl std::error::Error for StdoutError {}

/// Writes `args` to stdout (line-buffered).
pub fn write(args: fmt::Arguments<'_>) -> Result<(), StdoutError> {
    std::io::stdout()
        .lock()
        .write_fmt(args)
        .map_err(StdoutError)
}

/// Flushes stdout (what is still buffered at the end of a command).
pub fn flush() -> Result<(), StdoutError> {
    std::io::stdout().lock().flush().map_err(StdoutError)
}

/// `println!` that returns a [`StdoutError`] instead of panicking.
macro_rules! outln {
    () => { $crate::stdout::write(format_args!("\n")) };
    ($($arg:tt)*) => { $crate::stdout::write(format_args!("{}\n", format_args!($($arg)*))) };
}

/// `print!` that returns a [`StdoutError`] instead of panicking.
macro_rules! out {
    ($($arg:tt)*) => { $crate::stdout::write(format_args!($($arg)*)) };
}
