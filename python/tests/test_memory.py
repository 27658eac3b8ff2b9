"""Many searches in one process leak no memory."""

import allgrasp

PAGE = 4096


def resident_megabytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE / 2**20


def test_a_hundred_searches_leak_no_memory(ma1_dir):
    # One box of the MA-I demo grasp each time: the whole path (formulation, LPs,
    # Krawczyk, JSON, result objects) in well under a second.
    grasp = allgrasp.load_grasp(ma1_dir / "grasp-points.yaml")

    def search():
        result = allgrasp.solve_grasp(grasp, threads=1, max_boxes=1)
        assert result.stats["boxes_processed"] == 1

    for _ in range(10):  # the allocator's and CLP's working sets settle
        search()
    before = resident_megabytes()
    for _ in range(90):
        search()
    grown = resident_megabytes() - before
    # It stays within a page or two; keeping every result alive (about 40 kB each, its JSON
    # parsed) makes it 3.6 MB, a leaked formulation or LP far more.
    assert grown < 1, f"resident memory grew by {grown:.2f} MB over 90 searches"
