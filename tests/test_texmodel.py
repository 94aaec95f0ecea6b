"""The derivations of one sheet model as LaTeX (asymptotics.texmodel, python -m asymptotics texdoc --model)."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from asymptotics import model as M
from asymptotics import model_text, multiscale
from asymptotics.texdoc import main, tex
from asymptotics.texmodel import document, filename


@pytest.mark.parametrize("name", sorted(M.BUILTIN))
def test_document_shows_the_derived_equations(name):
    sheet = M.BUILTIN[name]
    doc = document(sheet)
    assert doc.startswith("\\documentclass") and doc.rstrip().endswith("\\end{document}")
    assert sheet.key in doc
    assert "\\section{Governing equations}" in doc
    assert "Bending moment" in doc
    try:
        lo = multiscale.leading_order(sheet)
    except ValueError as exc:  # the elastica: no wrinkle, and the document says why
        assert "has no wrinkle" in doc and str(exc)[:40].replace("_", "\\_") in doc
        return
    assert tex(lo.amplitude_equation) in doc and tex(lo.G1) in doc
    if sheet.left.kind == "clamped":
        assert "Not derived for this model" in doc  # Neumann thresholds do not apply to Dirichlet envelope ends


def test_a_toml_copy_gives_the_same_document(tmp_path):
    sheet = M.BUILTIN["winkler-hinged"]
    f = tmp_path / "copy.toml"
    # the text form leaves out the description (it is not part of the model's identity); a copy carries it
    head, _, rest = sheet.text().partition("\n")
    f.write_text(head + "\n" + f'description = "{sheet.description}"' + "\n" + rest)
    assert document(model_text.resolve(str(f))) == document(sheet)


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex not on PATH (CI installs texlive)")
def test_command_writes_and_compiles(tmp_path, capsys):
    assert main(["--model", "fluid-clamped", "--out", str(tmp_path), "--pdf", str(tmp_path / "pdf")]) == 0
    tex_file = tmp_path / filename(M.BUILTIN["fluid-clamped"])
    assert tex_file.exists() and (tmp_path / "pdf" / tex_file.with_suffix(".pdf").name).exists()
    if shutil.which("pdftotext"):
        txt = subprocess.run(["pdftotext", str(tmp_path / "pdf" / tex_file.with_suffix(".pdf").name), "-"],
                             capture_output=True, text=True, check=True).stdout
        assert "Derivations for the sheet model fluid-clamped" in txt


def test_command_rejects_an_unknown_model(capsys):
    assert main(["--model", "no-such-model"]) == 2
    assert "--model" in capsys.readouterr().err
