//! SIGINT, SIGTERM and SIGHUP for the command line: a run that asked to stop gracefully (the
//! optimiser keeps its front) is told so the first time; otherwise, or on a second signal,
//! every temporary file still being written is removed and the process exits with 130, the
//! targets left as they were.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, Once};

use crate::io::files;

/// The flag of the run that stops gracefully, if one is running.
static GRACEFUL: Mutex<Option<Arc<AtomicBool>>> = Mutex::new(None);

/// Installs the handler (once per process; later calls do nothing). Returns whether it is in
/// place.
pub(super) fn install() -> bool {
    static INSTALL: Once = Once::new();
    static INSTALLED: AtomicBool = AtomicBool::new(false);
    INSTALL.call_once(|| {
        let ok = ctrlc::set_handler(|| {
            let graceful = GRACEFUL
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .clone();
            if let Some(flag) = graceful
                && !flag.swap(true, Ordering::SeqCst)
            {
                return;
            }
            files::remove_live_temporaries();
            std::process::exit(130);
        })
        .is_ok();
        INSTALLED.store(ok, Ordering::SeqCst);
    });
    INSTALLED.load(Ordering::SeqCst)
}

/// A flag the first signal sets instead of ending the process (a second one still ends it).
pub(super) fn stop_gracefully() -> Option<Arc<AtomicBool>> {
    if !install() {
        return None;
    }
    let flag = Arc::new(AtomicBool::new(false));
    *GRACEFUL
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner) = Some(Arc::clone(&flag));
    Some(flag)
}
