//! Worker threads that each load the FMU once and then run jobs.

use std::path::Path;
use std::sync::mpsc::{channel, Sender};

use super::fmu::Fmu;

pub fn default_workers() -> usize {
    std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
}

type RunResult = Result<Vec<Vec<f64>>, String>;

/// `work` on every item, on up to `threads` threads at once (item k on thread k mod threads), the
/// results in the items' order; a panic in a thread is resumed here, as if the items had been
/// worked through in turn. For independent work between the pool's batches (noise models,
/// sensor fits) and for fits that share the pool.
pub fn on_threads<T: Send, R: Send>(items: Vec<T>, threads: usize, work: impl Fn(T) -> R + Sync) -> Vec<R> {
    let threads = threads.clamp(1, items.len().max(1));
    let mut shares: Vec<Vec<(usize, T)>> = (0..threads).map(|_| Vec::new()).collect();
    for (k, item) in items.into_iter().enumerate() {
        shares[k % threads].push((k, item));
    }
    let work = &work;
    let mut done: Vec<(usize, R)> = std::thread::scope(|scope| {
        let handles: Vec<_> = shares
            .into_iter()
            .map(|share| {
                scope.spawn(move || share.into_iter().map(|(k, t)| (k, work(t))).collect::<Vec<_>>())
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
    });
    done.sort_by_key(|(k, _)| *k);
    done.into_iter().map(|(_, r)| r).collect()
}

/// A job, its place in its batch, and where its batch's results go.
type Queued<J> = (usize, J, Sender<(usize, RunResult)>);

/// Worker threads that each load the FMU once and then run jobs through `work`: the many runs of
/// a diagnosis pay for extracting and loading the FMU only once per worker. Several threads may
/// run batches at once (independent fits side by side): each batch has its own reply channel, so
/// each caller gets its own results, in its jobs' order; the jobs of all batches share the
/// workers first come, first served.
pub struct Pool<J> {
    jobs: Option<Sender<Queued<J>>>,
    workers: Vec<std::thread::JoinHandle<()>>,
}

impl<J: Send + 'static> Pool<J> {
    pub fn new<W>(path: &Path, workers: usize, work: W) -> Pool<J>
    where
        W: Fn(&Fmu, J) -> RunResult + Send + Sync + 'static,
    {
        let path = path.to_owned();
        Pool::with_loader(workers, move || Fmu::load(&path), work)
    }

    /// Workers that each hold what `load` gives (an FMU; anything in the tests) and run jobs on it.
    pub fn with_loader<R, L, W>(workers: usize, load: L, work: W) -> Pool<J>
    where
        R: 'static,
        L: Fn() -> Result<R, String> + Send + Sync + 'static,
        W: Fn(&R, J) -> RunResult + Send + Sync + 'static,
    {
        use std::sync::{Arc, Mutex};
        let (job_tx, job_rx) = channel::<Queued<J>>();
        let job_rx = Arc::new(Mutex::new(job_rx));
        let (load, work) = (Arc::new(load), Arc::new(work));
        let handles = (0..workers.max(1))
            .map(|_| {
                let (job_rx, load, work) = (job_rx.clone(), load.clone(), work.clone());
                std::thread::spawn(move || {
                    let fmu = load();
                    loop {
                        let job = match job_rx.lock() {
                            Ok(rx) => rx.recv(),
                            Err(_) => break,
                        };
                        let Ok((i, job, reply)) = job else { break };
                        // A panic inside a run must not lose the job: it becomes that job's error.
                        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| match &fmu {
                            Ok(f) => work(f, job),
                            Err(e) => Err(e.clone()),
                        }))
                        .unwrap_or_else(|_| Err("the FMU run panicked".to_string()));
                        // A caller that went away (it cannot: `run` waits for all) loses only its own results.
                        let _ = reply.send((i, r));
                    }
                })
            })
            .collect();
        Pool { jobs: Some(job_tx), workers: handles }
    }

    /// Runs every job; the results keep the jobs' order. Safe to call from several threads at
    /// once.
    pub fn run(&self, jobs: Vec<J>) -> Vec<RunResult> {
        let n = jobs.len();
        let mut out: Vec<Option<RunResult>> = (0..n).map(|_| None).collect();
        let Some(tx) = &self.jobs else {
            return (0..n).map(|_| Err("the pool is closed".into())).collect();
        };
        let (reply, results) = channel();
        for (i, job) in jobs.into_iter().enumerate() {
            if tx.send((i, job, reply.clone())).is_err() {
                break;
            }
        }
        // Only the queued jobs hold the reply channel now: when the workers have stopped, their
        // jobs are dropped with it, and the receiving below ends instead of waiting forever.
        drop(reply);
        for _ in 0..n {
            match results.recv() {
                Ok((i, r)) => out[i] = Some(r),
                Err(_) => break,
            }
        }
        out.into_iter().map(|r| r.unwrap_or_else(|| Err("a worker stopped".into()))).collect()
    }
}

impl<J> Drop for Pool<J> {
    fn drop(&mut self) {
        self.jobs.take();
        for h in self.workers.drain(..) {
            let _ = h.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two threads submitting batches at once each get their own results, in their jobs' order.
    /// The first job of each batch waits at a barrier for the other's: so both batches are in
    /// flight at once whatever the scheduling, and batch A's first result comes after some of
    /// B's. The other jobs sleep for differing times, so that later jobs finish before earlier
    /// ones.
    #[test]
    fn concurrent_batches_get_their_own_results_in_order() {
        let barrier = std::sync::Arc::new(std::sync::Barrier::new(2));
        let pool: Pool<(u64, f64, bool)> = Pool::with_loader(
            2,
            || Ok(()),
            move |_: &(), (ms, v, wait): (u64, f64, bool)| {
                if wait {
                    barrier.wait();
                }
                std::thread::sleep(std::time::Duration::from_millis(ms));
                Ok(vec![vec![v]])
            },
        );
        let batch = |offset: f64| -> Vec<(u64, f64, bool)> {
            (0..12).map(|k| (((k * 7) % 5) as u64, offset + k as f64, k == 0)).collect()
        };
        let (a, b) = std::thread::scope(|s| {
            let a = s.spawn(|| pool.run(batch(100.0)));
            let b = s.spawn(|| pool.run(batch(200.0)));
            (a.join().unwrap(), b.join().unwrap())
        });
        for (offset, got) in [(100.0, a), (200.0, b)] {
            let values: Vec<f64> = got.into_iter().map(|r| r.unwrap()[0][0]).collect();
            let want: Vec<f64> = (0..12).map(|k| offset + k as f64).collect();
            assert_eq!(values, want);
        }
    }

    /// `on_threads` keeps the items' order whichever thread finishes first.
    #[test]
    fn on_threads_keeps_the_order() {
        let items: Vec<u64> = (0..10).collect();
        let got = on_threads(items, 3, |k| {
            std::thread::sleep(std::time::Duration::from_millis((10 - k) % 4));
            k * k
        });
        assert_eq!(got, (0..10).map(|k| k * k).collect::<Vec<u64>>());
    }

    /// A worker that cannot load gives every job its error, and the batch still ends.
    #[test]
    fn a_failed_load_is_every_jobs_error() {
        let pool: Pool<u32> =
            Pool::with_loader(2, || Err::<(), _>("no FMU".to_string()), |_: &(), _| Ok(Vec::new()));
        let r = pool.run(vec![1, 2, 3]);
        assert_eq!(r, vec![Err("no FMU".to_string()); 3]);
    }
}
