"""erl2d.serve: the page of `erl2d serve` in the background of a Python session, beside a run."""
import json
import os
import urllib.error
import urllib.request

import pytest

import erl2d
from conftest import SOURCE

SMOKE = os.path.join(SOURCE, "configs", "smoke.toml")


def get(url):
    with urllib.request.urlopen(url, timeout=10) as r:
        return r.status, r.read().decode()


def test_serve_shows_a_run_and_stops(tmp_path):
    out = erl2d.run(SMOKE, trials="0-1", threads=2, out=tmp_path / "smoke")
    with erl2d.serve(out, port=0, labels={"again": out}) as server:
        assert server.running and server.token == ""
        assert server.url == f"http://127.0.0.1:{server.port}/"
        status, page = get(server.url + "live/overview")
        assert status == 200
        assert page.count(">complete<") == 4  # two trials, shown for the folder and for its label
        status, state = get(server.url + "state")
        assert json.loads(state)["version"] >= 1
        status, figure = get(server.url + "trial/0/1/report_fitness.svg")
        assert figure.startswith("<svg")
        with pytest.raises(urllib.error.HTTPError) as e:
            get(server.url + "trial/0/0/file/..%2f..%2frun.json")
        assert e.value.code == 404
        port = server.port
    assert not server.running
    with pytest.raises(urllib.error.URLError):
        get(f"http://127.0.0.1:{port}/")


def test_serve_with_a_token_needs_it(tmp_path):
    out = erl2d.run(SMOKE, trials="0", threads=1, out=tmp_path / "one")
    server = erl2d.serve([out], port=0, token=True)
    try:
        assert len(server.token) == 32 and server.url.endswith("?token=" + server.token)
        with pytest.raises(urllib.error.HTTPError) as e:
            get(f"http://127.0.0.1:{server.port}/")
        assert e.value.code == 403
        assert get(server.url)[0] == 200
    finally:
        server.stop()


def test_serve_refuses_a_port_in_use(tmp_path):
    out = erl2d.run(SMOKE, trials="0", threads=1, out=tmp_path / "one")
    with erl2d.serve(out, port=0) as first:
        with pytest.raises(erl2d.InputError, match="cannot listen there"):
            erl2d.serve(out, port=first.port)
