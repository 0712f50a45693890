"""Regenerate the thin Voilà app notebooks in apps/ (run: python tools/make_apps.py).

Each app notebook only imports and displays an App class from rotorlab.ui; the gallery
(apps/index.ipynb) links them all with one line on what each teaches."""

from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

APPS = [
    ("hertz_contact", "HertzContactApp", "Hertz contact",
     "Contact ellipses, pressure and the load–deflection constant K of a ball between its "
     "races; exact elliptic integrals against the Brewe–Hamrock fits."),
    ("bearing_kinematics", "BearingKinematicsApp", "Bearing kinematics",
     "Cage, ball spin and the defect frequencies FTF, BPFO, BPFI and BSF for any ring speeds, "
     "with the harmonics and sidebands a defect produces."),
    ("load_distribution", "LoadDistributionApp", "Load distribution",
     "How a radial and axial load spreads over the balls: load zone, clearance against "
     "preload, ring displacement, stiffness over a ball pitch and the varying-compliance "
     "vibration, which is not monotonic in the clearance."),
    ("defect_spectra", "DefectSpectraApp", "Defect spectra",
     "A simulated 6206 with a spall on the outer race, the inner race or a ball: time signal, "
     "spectrum and envelope spectrum with BPFO, BPFI, 2×BSF and FTF marked, a healthy bearing "
     "beside the damaged one, and the thesis's outer-ring defect at 1180 rpm."),
    ("jeffcott_rotor", "JeffcottApp", "Jeffcott rotor",
     "Unbalance response of a disc on a flexible shaft: amplitude and phase against speed, "
     "critical speeds, transmitted force, and orbits that turn backward between the two "
     "criticals of anisotropic supports."),
    ("gyroscopic_splitting", "GyroscopicApp", "Gyroscopic splitting",
     "Campbell diagram of an overhung rotor: forward and backward whirl split with speed, "
     "more for a thin disc than for a drum; critical speeds, 3-D mode shapes, and the finite "
     "elements against the closed-form quartic."),
    ("support_models", "SupportModelsApp", "Support models",
     "The thesis rig on cylindrical joints, spherical joints, ball bearings and housings: "
     "its five natural frequencies against the measurements, hand tuning and a least-squares "
     "fit of the improved model, mode shapes and the Campbell diagram."),
    ("runup_order_tracking", "RunupApp", "Run-up and order tracking",
     "The thesis rig run up to 1200 rpm with 30 g or 66 g in the disc (and an outer-race "
     "spall): STFT Campbell diagram with the orders and natural frequencies, order map, "
     "order cuts, and why order tracking removes the smearing of a fixed-rate spectrum."),
]

KERNEL = {"display_name": "Python 3", "language": "python", "name": "python3"}
# Apps whose first run is a time simulation show their page first and simulate after
BACKGROUND_FIRST_RUN = {"DefectSpectraApp", "RunupApp"}


def app_notebook(module_class: str, title: str) -> nbformat.NotebookNode:
    nb = new_notebook(metadata={"kernelspec": KERNEL, "title": title})
    args = 'first_run="background"' if module_class in BACKGROUND_FIRST_RUN else ""
    nb.cells = [new_code_cell(f"from rotorlab.ui import {module_class}\n\n"
                              f"{module_class}({args}).widget",
                              id="app")]  # a fixed id: regenerating changes nothing
    return nb


def gallery() -> nbformat.NotebookNode:
    lines = ["# rotorlab app gallery", "",
             "Interactive apps for rotor–ball-bearing dynamics. Each runs offline in this "
             "browser; move a slider and the figures follow.", ""]
    for stem, _, title, teaches in APPS:
        lines.append(f"- **[{title}]({stem}.ipynb)** — {teaches}")
    lines += ["", "Course notebooks with the theory and exercises behind each app are in the "
              "`notebooks/` folder of the repository."]
    nb = new_notebook(metadata={"kernelspec": KERNEL, "title": "rotorlab apps"})
    nb.cells = [new_markdown_cell("\n".join(lines), id="gallery")]
    return nb


def main():
    apps = Path(__file__).resolve().parent.parent / "apps"
    apps.mkdir(exist_ok=True)
    for stem, cls, title, _ in APPS:
        nbformat.write(app_notebook(cls, title), apps / f"{stem}.ipynb")
    nbformat.write(gallery(), apps / "index.ipynb")


if __name__ == "__main__":
    main()
