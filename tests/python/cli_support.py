"""What the command-line tests share: running ``neurocore.cli.main`` in-process and reading its
one error line."""

from neurocore import cli


def run(argv, capsys):
    code = cli.main(argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def one_error_line(err):
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("neurocore: ") and "Traceback" not in err, err
    return lines[0]
