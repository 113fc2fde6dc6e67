# args: check --help
# exit: 0
--- stdout
model-check a PRISM model (dtmc, mdp, pomdp) against properties
Usage: recur check [OPTIONS] model

Positionals:
  model TEXT REQUIRED         PRISM model file

Options:
  -h,--help                   Print this help message and exit
  --props TEXT                PRISM properties file
  --prop TEXT ...             a property given on the command line (may repeat)
  --property INT ...          check only property N of the file (1-based; may repeat)
  --const TEXT                values of undefined constants: a=1,b=2 or ranges N=1:4, x=0:0.5:2
  --epsilon FLOAT             convergence threshold of iterative methods (default 1e-6)
  --absolute                  use the absolute instead of the relative convergence criterion
  --max-iters UINT            iteration cap of iterative methods (default 100000)
  --sound                     certified results within epsilon, with their error bound (the default)
  --plain-vi                  PRISM's plain value iteration, for comparison: no guaranteed error bound
  --exact                     exact rational arithmetic (PRISM's -exact): results as fractions like 1/3
  --gauss-seidel              Gauss-Seidel value iteration
  --gridresolution UINT       POMDP fixed-grid resolution (default 10; synth: the scenario's)
  --no-fix-deadlocks          treat deadlock states as an error instead of adding self-loops
  --max-states UINT           stop (exit 4) when a model or belief space exceeds N states
  --memory-limit TEXT         stop (exit 4) before exceeding this much memory, e.g. 8g (default: 80% of RAM)
  --timeout FLOAT             stop (exit 4) after this many seconds; synth (auto, exact, large-scale): planning stops at 3/4 of it with the best verified schedule and a lower bound (exit 4 only when none was found)
  --json                      print one JSON document on stdout and nothing else
  --quiet                     no progress on stderr
  --progress                  progress lines on stderr even when it is not a terminal (a log file, a pipe), also with --json (whose document stays alone on stdout); --quiet still silences them
  --export-model TEXT         write the built model in PRISM's explicit formats (BASE.tra, ...)
  --out TEXT                  write the outputs into folder DIR (created when missing); import: the scenario into FILE
  --export-strategy TEXT      write the strategy of the (last) optimising property to FILE

Exit codes: 0 done (synth/verify: every requirement holds), 1 a requirement does not hold, 2 bad input or usage, 3 unsupported feature, 4 a limit was reached, 70 internal error.
--- stderr

