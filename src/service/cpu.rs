//! CPU time of the calling thread and of the whole process, so the service can say how much of
//! its CPU the model calls take (`hmdposer_model_cpu_seconds` against `process_cpu_seconds`).
//! Linux only; elsewhere both are None and the metrics stay at zero or absent.

use std::time::Duration;

/// CPU time the calling thread has used.
pub fn thread_time() -> Option<Duration> {
    #[cfg(target_os = "linux")]
    return clock(libc::CLOCK_THREAD_CPUTIME_ID);
    #[cfg(not(target_os = "linux"))]
    return None;
}

/// CPU time every thread of the process has used, user and system.
pub fn process_time() -> Option<Duration> {
    #[cfg(target_os = "linux")]
    return clock(libc::CLOCK_PROCESS_CPUTIME_ID);
    #[cfg(not(target_os = "linux"))]
    return None;
}

#[cfg(target_os = "linux")]
fn clock(id: libc::clockid_t) -> Option<Duration> {
    let mut now = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // Safety: clock_gettime writes one timespec through a valid, exclusive pointer.
    let status = unsafe { libc::clock_gettime(id, &mut now) };
    (status == 0).then(|| Duration::new(now.tv_sec as u64, now.tv_nsec as u32))
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    #[test]
    fn busy_work_advances_the_thread_and_process_clocks() {
        let (thread0, process0) = (thread_time().unwrap(), process_time().unwrap());
        let started = std::time::Instant::now();
        let mut x = 0u64;
        while started.elapsed() < Duration::from_millis(30) {
            x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
        }
        let (thread1, process1) = (thread_time().unwrap(), process_time().unwrap());
        let spent = thread1 - thread0;
        // The spin ran on this thread; preemption can only make its CPU time smaller.
        assert!(spent >= Duration::from_millis(5), "{spent:?}");
        assert!(spent <= started.elapsed() + Duration::from_millis(1));
        assert!(
            process1 - process0 >= spent,
            "the process clock counts this thread"
        );
    }
}
