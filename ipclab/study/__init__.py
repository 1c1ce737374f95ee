"""The paper's offline study (Sec. IV-A, Tables 1, 3 and 4) re-run: five variants, their scores beside the
paper's, and the report ``ipclab reproduce`` writes (notebook 08).

- [ipclab.study.variants][]: the five variants and their checkpoints, with their provenance;
- [ipclab.study.from_scratch][]: record the data and train the five, resumably;
- [ipclab.study.parallel][]: evaluate several variants at once, one process per input set;
- [ipclab.study.offline][]: the study itself, ``reproduce``: evaluate, cache, compare;
- [ipclab.study.agreement][]: does the bundled test split tell the truth about the full one;
- [ipclab.study.tables][], [ipclab.study.figures][] and [ipclab.study.report][]: the tables, the pictures
  and the report folder;
- [ipclab.study.light][]: how far the time of day moves each driver's waypoints at the same poses (the
  camera baselines beside DeepIPCv2, notebook 11).
- [ipclab.study.steering][]: Algorithm 1's tuning chosen on online-validation drives, and the scores of any
  online test of the network (notebook 12);
- [ipclab.study.labels][]: how much of a deviation the recorded and the intended waypoint labels show
  (notebook 12);
- [ipclab.study.epochs][]: a training run's epoch chosen on online-validation drives (the study's one
  recipe, ``scripts/train_study.sh``).

The online part of ``ipclab reproduce --online`` is [ipclab.online.report][].
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "kept_epochs": "epochs", "select_epoch": "epochs",
    "draw_frame": "figures", "explain_frame": "figures", "worst_frames": "figures",
    "train_variants": "from_scratch",
    "light_shift": "light",
    "data_fingerprint": "offline", "EVAL_CACHE": "offline", "evaluate_runs": "offline",
    "reproduce": "offline",
    "summary_text": "report",
    "label_response": "labels", "label_study": "labels",
    "score_folder": "steering", "select_steering": "steering", "SELECTION": "steering",
    "conditions": "tables",
    "evaluation_dataset": "variants", "load_variant": "variants", "VariantRun": "variants",
    "VARIANTS": "variants",
})
