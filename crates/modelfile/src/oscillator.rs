//! [`FileOscillator`]: a model file's oscillator for every experiment of `roadchaos-escape`,
//! its batches evaluating the tapes for [`LANES`] lanes at once (the shared phase — the
//! forcing's terms of time — once per call) in registers of their own, one trajectory's in a
//! per-thread scratch.

use std::cell::RefCell;
use std::sync::Arc;

use roadchaos_escape::{LANES, Oscillator};
use roadchaos_expr::{SharedValues, Tape};
use roadchaos_ode::{BatchSystem, Jacobian, System};

use crate::compile::Compiled;
use crate::error::ModelFileError;
use crate::spec::ModelFile;

thread_local! {
    /// The registers of one-trajectory calls.
    static ONE_REGISTERS: RefCell<Vec<[f64; 1]>> = const { RefCell::new(Vec::new()) };
}

/// Runs `tape` on `L` lanes with the inputs `set` writes into the registers, then `get` reads
/// the outputs.
#[inline(always)]
fn run<const L: usize, R>(
    scratch: &'static std::thread::LocalKey<RefCell<Vec<[f64; L]>>>,
    tape: &Tape,
    shared: &SharedValues,
    set: impl FnOnce(&mut [[f64; L]]),
    get: impl FnOnce(&Tape, &[[f64; L]]) -> R,
) -> R {
    scratch.with_borrow_mut(|regs| {
        if regs.len() < tape.registers() {
            regs.resize(tape.registers(), [0.0; L]);
        }
        set(regs);
        tape.lanes(shared, regs);
        get(tape, regs)
    })
}

/// The `'static` copy of a state's label (the trait's names are `'static`): each distinct label
/// is made once per process, however many oscillators are built.
fn interned(label: String) -> &'static str {
    static LABELS: std::sync::Mutex<std::collections::BTreeSet<&'static str>> =
        std::sync::Mutex::new(std::collections::BTreeSet::new());
    let mut labels = LABELS
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    if let Some(l) = labels.get(label.as_str()) {
        return l;
    }
    let l: &'static str = Box::leak(label.into_boxed_str());
    labels.insert(l);
    l
}

/// A model file's oscillator at one set of parameter values, with `N` states (`M = 2N`).
///
/// ```
/// use roadchaos_escape::Oscillator;
/// use roadchaos_modelfile::{FileOscillator, ModelFile};
/// let file = ModelFile::parse(r#"
/// [parameters]
/// delta = 0.1
/// [[state]]
/// name = "x"
/// rate = "v"
/// [[state]]
/// name = "v"
/// rate = "-delta*v - x + x^2 + a*sin(omega*t)"
/// [escape]
/// margin = "x - 2"
/// [well]
/// margin = "max(x - 1, v^2/2 + x^2/2 - x^3/3 - 1/6)"
/// "#).unwrap();
/// let ht: FileOscillator<2, 4> = FileOscillator::new(&file, &[("delta", 0.2)]).unwrap();
/// assert!(ht.in_well(0.0, 0.0) && !ht.in_well(1.1, 0.0));
/// assert!(ht.escaped(&[2.01, 0.0]) && !ht.escaped(&[1.9, 5.0]));
/// ```
#[derive(Debug, Clone)]
pub struct FileOscillator<const N: usize, const M: usize> {
    compiled: Arc<Compiled>,
    names: [&'static str; N],
    rest: [f64; N],
}

impl<const N: usize, const M: usize> FileOscillator<N, M> {
    /// The oscillator of `file` with the parameters `overrides` changed from their defaults;
    /// refused where `N` is not the file's number of states or `M` is not `2N`.
    pub fn new(file: &ModelFile, overrides: &[(&str, f64)]) -> Result<Self, ModelFileError> {
        if file.dimension() != N || M != 2 * N {
            return Err(ModelFileError::at(
                file.text(),
                0,
                format!("the model has {} states, not {N}", file.dimension()),
            ));
        }
        let values = file
            .values(overrides)
            .map_err(|m| ModelFileError::at(file.text(), 0, m))?;
        let compiled = file.compile(&values)?;
        let names = std::array::from_fn(|k| {
            let s = &file.states()[k];
            let label = match &s.unit {
                Some(u) => format!("{} [{u}]", s.name),
                None => s.name.clone(),
            };
            interned(label)
        });
        let rest = std::array::from_fn(|k| file.rest()[k]);
        Ok(Self {
            compiled,
            names,
            rest,
        })
    }

    /// A margin tape on the state `y` (registers `1..1 + N`), on the stack where it is small.
    fn margin(&self, tape: &Tape, y: &[f64]) -> f64 {
        const SMALL: usize = 32;
        let shared = tape.shared(&[0.0, 1.0]);
        let set = |r: &mut [[f64; 1]]| {
            for k in 0..N {
                r[1 + k] = [y[k]];
            }
        };
        if tape.registers() <= SMALL {
            let mut r = [[0.0; 1]; SMALL];
            set(&mut r);
            tape.lanes(&shared, &mut r);
            return tape.output(0, &shared, &r)[0];
        }
        run(&ONE_REGISTERS, tape, &shared, set, |t, r| {
            t.output(0, &shared, r)[0]
        })
    }

    /// The escape margin of `y`.
    #[inline(always)]
    fn escape_value(&self, y: &[f64]) -> f64 {
        match self.compiled.escape_form.value(y) {
            Some(m) => m,
            None => self.margin(&self.compiled.escape, y),
        }
    }
}

/// [`LANES`] lanes of a [`FileOscillator`] at one frequency, with the lane registers of its
/// calls (a batch is integrated by one thread at a time: the lock is never contended, and the
/// tape's loop is compiled into the integrator's own, vectorised, loop).
#[derive(Debug)]
pub struct FileBatch<const N: usize> {
    compiled: Arc<Compiled>,
    omega: f64,
    a: [f64; LANES],
    registers: std::sync::Mutex<Vec<[f64; LANES]>>,
}

impl<const N: usize> Clone for FileBatch<N> {
    fn clone(&self) -> Self {
        Self::new(Arc::clone(&self.compiled), self.omega, self.a)
    }
}

impl<const N: usize> FileBatch<N> {
    fn new(compiled: Arc<Compiled>, omega: f64, a: [f64; LANES]) -> Self {
        let size = compiled.rhs.registers().max(compiled.tangent.registers());
        Self {
            compiled,
            omega,
            a,
            registers: std::sync::Mutex::new(vec![[0.0; LANES]; size]),
        }
    }

    /// `tape` on the lanes: the amplitude and `y` in, `dy` out.
    #[inline(always)]
    fn eval<const K: usize>(
        &self,
        tape: &Tape,
        s: &SharedValues,
        y: &[[f64; LANES]; K],
        dy: &mut [[f64; LANES]; K],
    ) {
        let mut regs = self
            .registers
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        regs[0] = self.a;
        regs[1..1 + K].copy_from_slice(y);
        tape.lanes(s, &mut regs);
        (0..K).for_each(|k| dy[k] = tape.output(k, s, &regs));
    }
}

/// [`FileBatch`] with a tangent vector per lane.
#[derive(Debug, Clone)]
pub struct FileTangentBatch<const N: usize>(FileBatch<N>);

/// One trajectory of a [`FileOscillator`].
#[derive(Debug, Clone)]
pub struct FileSingle<const N: usize> {
    compiled: Arc<Compiled>,
    omega: f64,
    a: f64,
}

impl<const N: usize> BatchSystem<N, LANES> for FileBatch<N> {
    type AtTime = SharedValues;
    #[inline(always)]
    fn at_time(&self, t: f64) -> SharedValues {
        self.compiled.rhs.shared(&[t, self.omega])
    }
    #[inline(always)]
    fn rhs(&self, s: &SharedValues, y: &[[f64; LANES]; N], dy: &mut [[f64; LANES]; N]) {
        self.eval(&self.compiled.rhs, s, y, dy);
    }
}

impl<const N: usize, const M: usize> BatchSystem<M, LANES> for FileTangentBatch<N> {
    type AtTime = SharedValues;
    #[inline(always)]
    fn at_time(&self, t: f64) -> SharedValues {
        self.0.compiled.tangent.shared(&[t, self.0.omega])
    }
    #[inline(always)]
    fn rhs(&self, s: &SharedValues, z: &[[f64; LANES]; M], dz: &mut [[f64; LANES]; M]) {
        self.0.eval(&self.0.compiled.tangent, s, z, dz);
    }
}

impl<const N: usize> FileSingle<N> {
    /// `tape` at time `t` and state `y` (the amplitude in register 0); `get` reads its outputs.
    #[inline]
    fn at<R>(
        &self,
        tape: &Tape,
        t: f64,
        y: &[f64; N],
        get: impl FnOnce(&SharedValues, &[[f64; 1]]) -> R,
    ) -> R {
        let shared = tape.shared(&[t, self.omega]);
        let set = |r: &mut [[f64; 1]]| {
            r[0] = [self.a];
            for k in 0..N {
                r[1 + k] = [y[k]];
            }
        };
        run(&ONE_REGISTERS, tape, &shared, set, |_, r| get(&shared, r))
    }
}

impl<const N: usize> System<N> for FileSingle<N> {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        let tape = &self.compiled.rhs;
        self.at(tape, t, y, |s, r| {
            (0..N).for_each(|k| dy[k] = tape.output(k, s, r)[0])
        });
    }
}

impl<const N: usize> Jacobian<N> for FileSingle<N> {
    fn jacobian(&self, t: f64, y: &[f64; N], jac: &mut [[f64; N]; N]) {
        let tape = &self.compiled.jacobian;
        self.at(tape, t, y, |s, r| {
            for i in 0..N {
                for j in 0..N {
                    jac[i][j] = tape.output(i * N + j, s, r)[0];
                }
            }
        });
    }
}

impl<const N: usize, const M: usize> Oscillator<N, M> for FileOscillator<N, M> {
    type Batch = FileBatch<N>;
    type TangentBatch = FileTangentBatch<N>;
    type Single = FileSingle<N>;

    fn batch(&self, omega: f64, a: [f64; LANES]) -> FileBatch<N> {
        FileBatch::new(Arc::clone(&self.compiled), omega, a)
    }
    fn tangent_batch(&self, omega: f64, a: [f64; LANES]) -> FileTangentBatch<N> {
        FileTangentBatch(self.batch(omega, a))
    }
    fn single(&self, omega: f64, a: f64) -> FileSingle<N> {
        FileSingle {
            compiled: Arc::clone(&self.compiled),
            omega,
            a,
        }
    }
    fn component_names(&self) -> [&'static str; N] {
        self.names
    }
    #[inline(always)]
    fn escaped(&self, state: &[f64]) -> bool {
        self.escape_value(state) > 0.0
    }
    #[inline(always)]
    fn escape_margin(&self, state: &[f64; N]) -> f64 {
        self.escape_value(state)
    }
    fn rest(&self) -> [f64; N] {
        self.rest
    }
    fn basin_state(&self, omega: f64, a: f64, q: f64, p: f64) -> [f64; N] {
        let mut s = self.rest;
        s[0] = q;
        s[1] = p;
        let c = &self.compiled;
        if !c.basin.is_empty() {
            let mut vars = [f64::NAN; 3 + crate::MAX_STATES];
            vars[..5].copy_from_slice(&[f64::NAN, omega, a, q, p]);
            for (k, b) in c.basin.iter().enumerate() {
                s[2 + k] = c.graph.eval(*b, &vars[..3 + N]);
            }
        }
        s
    }
    fn in_well(&self, q: f64, p: f64) -> bool {
        let mut s = self.rest;
        s[0] = q;
        s[1] = p;
        self.margin(&self.compiled.well, &s) < 0.0
    }
}

/// A model file's oscillator at the size the file says, for callers that learn it at run time
/// (the command line, Python): the state sizes they run, 2 to 4.
#[derive(Debug, Clone)]
pub enum SizedOscillator {
    /// Two states (one degree of freedom).
    Two(FileOscillator<2, 4>),
    /// Three states.
    Three(FileOscillator<3, 6>),
    /// Four states (two degrees of freedom).
    Four(FileOscillator<4, 8>),
}

impl SizedOscillator {
    /// The state sizes it holds.
    pub const STATES: std::ops::RangeInclusive<usize> = 2..=4;

    /// The oscillator of `file` with `overrides`, at the file's size; refused for a size
    /// outside [`STATES`](Self::STATES).
    pub fn new(file: &ModelFile, overrides: &[(&str, f64)]) -> Result<Self, ModelFileError> {
        match file.dimension() {
            2 => FileOscillator::new(file, overrides).map(Self::Two),
            3 => FileOscillator::new(file, overrides).map(Self::Three),
            4 => FileOscillator::new(file, overrides).map(Self::Four),
            n => Err(ModelFileError::at(
                file.text(),
                0,
                format!(
                    "{n} states; model files of {} to {} states run here",
                    Self::STATES.start(),
                    Self::STATES.end()
                ),
            )),
        }
    }
}
