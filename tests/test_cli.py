"""The command line: subcommands, help, and a non-zero exit naming a failed check."""
import pytest

from crosscheck.libraries import pinocchio as pinocchio_adapter
from crosscheck.__main__ import main


@pytest.mark.parametrize("command", ["report", "crosscheck", "prove", "ik"])
def test_every_subcommand_has_help(command, capsys):
    with pytest.raises(SystemExit) as exc:
        main([command, "--help"])
    assert exc.value.code == 0 and "usage" in capsys.readouterr().out


def test_crosscheck_command_agrees(capsys):
    assert main(["crosscheck", "--n", "20", "--libraries", "pinocchio"]) == 0
    assert "| irb1400 | pinocchio | dh |" in capsys.readouterr().out


def test_crosscheck_command_fails_naming_the_check(monkeypatch, capsys):
    real = pinocchio_adapter.jacobian
    monkeypatch.setattr(pinocchio_adapter, "jacobian", lambda m, q: real(m, q) * (1 + 1e-6))
    assert main(["crosscheck", "--n", "20", "--libraries", "pinocchio"]) == 1
    err = capsys.readouterr().err
    assert "FAILED irb1400/pinocchio/dh/random: jacobian" in err


def test_prove_command_lists_the_errata(capsys):
    assert main(["prove"]) == 0
    out = capsys.readouterr().out
    assert "misprint" in out and "dz6 = dx7" in out


def test_bad_arguments_exit_with_usage():
    with pytest.raises(SystemExit) as exc:
        main(["crosscheck", "--n", "0"])
    assert exc.value.code == 2
