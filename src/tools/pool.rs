//! Worker threads that each load the FMU once and then run jobs.

use std::path::Path;

use super::fmu::Fmu;

pub fn default_workers() -> usize {
    std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
}

/// Worker threads that each load the FMU once and then run jobs through `work`: the many runs of
/// a diagnosis pay for extracting and loading the FMU only once per worker.
type JobResult = (usize, Result<Vec<Vec<f64>>, String>);

pub struct Pool<J> {
    jobs: Option<std::sync::mpsc::Sender<(usize, J)>>,
    results: std::sync::mpsc::Receiver<JobResult>,
    workers: Vec<std::thread::JoinHandle<()>>,
}

impl<J: Send + 'static> Pool<J> {
    pub fn new<W>(path: &Path, workers: usize, work: W) -> Pool<J>
    where
        W: Fn(&Fmu, J) -> Result<Vec<Vec<f64>>, String> + Send + Sync + 'static,
    {
        use std::sync::{mpsc, Arc, Mutex};
        let (job_tx, job_rx) = mpsc::channel::<(usize, J)>();
        let job_rx = Arc::new(Mutex::new(job_rx));
        let (res_tx, res_rx) = mpsc::channel::<JobResult>();
        let work = Arc::new(work);
        let handles = (0..workers.max(1))
            .map(|_| {
                let (job_rx, res_tx, work) = (job_rx.clone(), res_tx.clone(), work.clone());
                let path = path.to_owned();
                std::thread::spawn(move || {
                    let fmu = Fmu::load(&path);
                    loop {
                        let job = match job_rx.lock() {
                            Ok(rx) => rx.recv(),
                            Err(_) => break,
                        };
                        let Ok((i, job)) = job else { break };
                        // A panic inside a run must not lose the job: it becomes that job's error.
                        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| match &fmu {
                            Ok(f) => work(f, job),
                            Err(e) => Err(e.clone()),
                        }))
                        .unwrap_or_else(|_| Err("the FMU run panicked".to_string()));
                        if res_tx.send((i, r)).is_err() {
                            break;
                        }
                    }
                })
            })
            .collect();
        Pool { jobs: Some(job_tx), results: res_rx, workers: handles }
    }

    /// Runs every job; the results keep the jobs' order.
    pub fn run(&self, jobs: Vec<J>) -> Vec<Result<Vec<Vec<f64>>, String>> {
        let n = jobs.len();
        let mut out: Vec<Option<Result<Vec<Vec<f64>>, String>>> = (0..n).map(|_| None).collect();
        let Some(tx) = &self.jobs else {
            return (0..n).map(|_| Err("the pool is closed".into())).collect();
        };
        for (i, job) in jobs.into_iter().enumerate() {
            if tx.send((i, job)).is_err() {
                break;
            }
        }
        for _ in 0..n {
            match self.results.recv() {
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
