#!/usr/bin/env python3
"""Writes the benchmark genomes small.json, medium.json, large.json (deterministic: fixed seeds).

Generic particle class layout: inputs Px Py Pz Dc (ids 0-3), bias (id 4), outputs Vx Vy Vz R G B
(ids 5-10), hidden ids from 11. Hidden nodes form a layered feed-forward net: each hidden node
takes `fan_in` sources among the inputs, the bias and earlier hidden nodes; each output takes
sources among the hidden nodes (and now and then an input). Every hidden node feeds something
later, so compile() prunes nothing. Weights uniform in [-2, 2], 4 decimals.

Usage: python3 bench/genomes/generate.py   (rewrites the three files beside this script)
"""
import json
import os
import random

N_IN, BIAS, N_OUT, FIRST_HIDDEN = 4, 4, 6, 11
SPECS = {  # name: (hidden nodes, hidden fan-in, output fan-in, seed)
    "small": (4, 2, 2, 1),      # 8 + 12 = 20 connections
    "medium": (16, 2, 4, 2),    # ~60
    "large": (48, 3, 9, 3),     # ~200
}


def build(n_hidden, fan_in, out_fan_in, seed):
    rng = random.Random(seed)
    nodes = [{"id": i, "kind": "input"} for i in range(N_IN)]
    nodes.append({"id": BIAS, "kind": "bias"})
    nodes += [{"id": N_IN + 1 + o, "kind": "output"} for o in range(N_OUT)]
    hidden = [FIRST_HIDDEN + h for h in range(n_hidden)]
    nodes += [{"id": h, "kind": "hidden", "activation": "tanh"} for h in hidden]
    edges = []  # (in, out)

    def add(a, b):
        if (a, b) not in edges:
            edges.append((a, b))

    sources = list(range(N_IN + 1))
    for i, h in enumerate(hidden):
        pool = sources + hidden[:i]
        for s in rng.sample(pool, min(fan_in, len(pool))):
            add(s, h)
    outputs = [N_IN + 1 + o for o in range(N_OUT)]
    for o in outputs:
        pool = hidden if rng.random() < 0.8 else hidden + sources
        for s in rng.sample(pool, min(out_fan_in, len(pool))):
            add(s, o)
    # Every hidden node must feed something later (else compile prunes it).
    for i, h in enumerate(hidden):
        if not any(a == h for a, _ in edges):
            later = hidden[i + 1:] + outputs
            add(h, rng.choice(later))
    connections = [
        {"innovation": k, "in": a, "out": b, "weight": round(rng.uniform(-2, 2), 4),
         "enabled": True}
        for k, (a, b) in enumerate(edges)
    ]
    return {"format": "neatfx.genome", "version": 1, "hidden_activation": "tanh",
            "output_activation": "tanh", "per_node_activation": False,
            "nodes": nodes, "connections": connections}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for name, spec in SPECS.items():
        genome = build(*spec)
        with open(os.path.join(here, name + ".json"), "w") as f:
            json.dump(genome, f, indent=1)
            f.write("\n")
        print(name, len(genome["nodes"]) - 11, "hidden", len(genome["connections"]),
              "connections")


if __name__ == "__main__":
    main()
