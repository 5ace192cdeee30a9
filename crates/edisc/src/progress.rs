//! Progress on stderr for long computations: an [`indicatif`] bar redrawn by time (a few times
//! a second, with the elapsed time and an ETA), cleared when the work ends, when the bar is
//! dropped (an error path) and on Ctrl-C ([`clear_on_interrupt`]).
//!
//! A bar is drawn only when asked for and stderr is a terminal, or when the environment
//! variable `EDISC_PROGRESS=always` forces it (then it is written to stderr as plain ANSI text,
//! for tests and logs). Nothing on stdout ever depends on it.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle, TermLike};
use std::io::{IsTerminal, Write};
use std::sync::Mutex;
use std::time::Duration;

/// The bar to clear if the process is interrupted.
static ACTIVE: Mutex<Option<ProgressBar>> = Mutex::new(None);

/// A progress display; hidden when progress is off. Cleared on [`Progress::finish`] or drop.
#[derive(Debug)]
pub struct Progress {
    bar: ProgressBar,
}

/// Whether `EDISC_PROGRESS=always` forces the display.
fn forced() -> bool {
    std::env::var_os("EDISC_PROGRESS").is_some_and(|v| v == "always")
}

/// stderr as a plain terminal, for the forced display.
#[derive(Debug)]
struct RawStderr;

impl RawStderr {
    fn put(&self, s: &str) -> std::io::Result<()> {
        std::io::stderr().write_all(s.as_bytes())
    }
}

impl TermLike for RawStderr {
    fn width(&self) -> u16 {
        100
    }
    fn move_cursor_up(&self, n: usize) -> std::io::Result<()> {
        if n > 0 {
            self.put(&format!("\x1b[{n}A"))
        } else {
            Ok(())
        }
    }
    fn move_cursor_down(&self, n: usize) -> std::io::Result<()> {
        if n > 0 {
            self.put(&format!("\x1b[{n}B"))
        } else {
            Ok(())
        }
    }
    fn move_cursor_right(&self, n: usize) -> std::io::Result<()> {
        if n > 0 {
            self.put(&format!("\x1b[{n}C"))
        } else {
            Ok(())
        }
    }
    fn move_cursor_left(&self, n: usize) -> std::io::Result<()> {
        if n > 0 {
            self.put(&format!("\x1b[{n}D"))
        } else {
            Ok(())
        }
    }
    fn write_line(&self, s: &str) -> std::io::Result<()> {
        self.put(&format!("{s}\n"))
    }
    fn write_str(&self, s: &str) -> std::io::Result<()> {
        self.put(s)
    }
    fn clear_line(&self) -> std::io::Result<()> {
        self.put("\r\x1b[2K")
    }
    fn flush(&self) -> std::io::Result<()> {
        std::io::stderr().flush()
    }
}

fn target(show: bool) -> ProgressDrawTarget {
    if show && forced() {
        ProgressDrawTarget::term_like_with_hz(Box::new(RawStderr), 4)
    } else if show && std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr_with_hz(4)
    } else {
        ProgressDrawTarget::hidden()
    }
}

impl Progress {
    /// A bar of `total` units labelled `label` (`"sweep"`, `"pivots"`): `done/total units`,
    /// elapsed time and ETA. Hidden unless `show` (and a terminal, or forced).
    pub fn bar(label: &str, unit: &str, total: u64, show: bool) -> Progress {
        let bar = ProgressBar::with_draw_target(Some(total), target(show));
        bar.set_style(
            ProgressStyle::with_template(&format!(
                "{label}: {{pos}}/{{len}} {unit} [{{elapsed_precise}}, ETA {{eta}}] {{wide_bar}}"
            ))
            .expect("a valid template"),
        );
        Progress::register(bar)
    }

    /// A spinner with the elapsed time, for work whose size is not known as it runs.
    pub fn spinner(label: &str, show: bool) -> Progress {
        let bar = ProgressBar::with_draw_target(None, target(show));
        bar.set_style(
            ProgressStyle::with_template(&format!("{label}: {{spinner}} {{elapsed_precise}}"))
                .expect("a valid template"),
        );
        Progress::register(bar)
    }

    fn register(bar: ProgressBar) -> Progress {
        // Drawn at once (a phase that ends before the first tick is still seen), then
        // redrawn by time even when the work reports rarely, so the clock and ETA move.
        bar.tick();
        bar.enable_steady_tick(Duration::from_millis(250));
        *ACTIVE.lock().unwrap_or_else(|e| e.into_inner()) = Some(bar.clone());
        Progress { bar }
    }

    /// Sets the units done so far. Cheap; callable from any thread.
    pub fn set(&self, done: u64) {
        self.bar.set_position(done);
    }

    /// Sets the total, when the work learns it as it starts.
    pub fn set_length(&self, total: u64) {
        self.bar.set_length(total);
    }

    /// Clears the display.
    pub fn finish(self) {
        drop(self);
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
        let mut active = ACTIVE.lock().unwrap_or_else(|e| e.into_inner());
        if active.as_ref().is_some_and(|b| b.is_finished()) {
            *active = None;
        }
    }
}

/// Installs the Ctrl-C handler: clears the progress display, says so on stderr and exits
/// with 130 (128 + SIGINT), as a shell expects. Call once, at start.
pub fn clear_on_interrupt() {
    // If a handler cannot be installed, Ctrl-C still stops the process; only the line stays.
    let _ = ctrlc::set_handler(|| {
        if let Some(bar) = ACTIVE.lock().unwrap_or_else(|e| e.into_inner()).take() {
            bar.finish_and_clear();
        }
        eprintln!("edisc: interrupted");
        std::process::exit(130);
    });
}
