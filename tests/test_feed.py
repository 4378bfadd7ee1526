"""Feeding the device (``lacma_mjx.data.feed``): frames gathered from a device-resident
cache equal the host-collated ones, batch for batch (filler rows and padding included); the
prefetching thread keeps order, passes errors through and stops when closed; the frame source
is chosen and refused by name and size. (That a run trained this way ends with the host
run's weights is in ``test_imitate.test_resume_continues_exactly``.)"""

from __future__ import annotations

import threading
import time

import jax
import numpy as np
import pytest

from lacma_mjx.data import feed
from lacma_mjx.data.batches import FRAME_KEYS, ImitationDataset, bucket_shapes


@pytest.fixture(scope="module")
def train_ds(tiny_data):
    return ImitationDataset(tiny_data, "train", progress=False)


@pytest.fixture(scope="module")
def device_frames(train_ds):
    # a chunk of 3 rows: the upload goes through several partial transfers and a short last one
    row = sum(getattr(train_ds.frames, k)[0].nbytes for k in FRAME_KEYS)
    return feed.DeviceFrames.upload(train_ds.frames, chunk_bytes=3 * row)


def test_upload_copies_every_row(train_ds, device_frames):
    for k in FRAME_KEYS:
        got = np.asarray(device_frames.arrays[k])
        np.testing.assert_array_equal(got, np.asarray(getattr(train_ds.frames, k)))
        assert got.dtype == getattr(train_ds.frames, k).dtype
    assert device_frames.nbytes == feed.cache_bytes([train_ds.frames])


@pytest.mark.parametrize("bucketed", [False, True], ids=["one_shape", "length_buckets"])
def test_gathered_batches_equal_host_batches(train_ds, device_frames, bucketed):
    """Every batch of an epoch (batch 5: the last one is short, filled with masked copies of
    its first row), collated with frame indices and gathered inside jit, equals the
    host-collated batch in every key, dtype and padded entry."""
    gather = jax.jit(feed.gather_frames)
    kw = dict(seed=3, epoch=1)
    if bucketed:
        shapes = bucket_shapes([train_ds], max_shapes=3)
        host = list(train_ds.bucketed_batches(5, shapes, **kw))
        index = list(train_ds.bucketed_batches(5, shapes, frames="index", **kw))
    else:
        host = list(train_ds.fixed_batches(5, train_ds.max_sizes, **kw))
        index = list(train_ds.fixed_batches(5, train_ds.max_sizes, frames="index", **kw))
    assert len(host) == len(index) == train_ds.num_batches(5) and len(train_ds) % 5
    for h, i in zip(host, index):
        assert set(FRAME_KEYS).isdisjoint(i) and "frame_index" not in h
        real = i["frame_index"] >= 0
        assert (real.sum(axis=1) == i["length"]).all()  # every real step has its row
        got = jax.device_get(gather(device_frames.arrays, i))
        assert set(got) == set(h)
        for k in h:
            assert got[k].dtype == h[k].dtype, k
            np.testing.assert_array_equal(got[k], h[k], err_msg=k)
        # padded steps hold zero frames; filler rows copy the first row's frames
        assert not got["rgb"][~real].any()


def test_collate_rejects_an_unknown_frame_mode(train_ds):
    with pytest.raises(ValueError, match="frames must be one of"):
        train_ds.collate([0], frames="gpu")


def test_prefetch_keeps_order_and_applies_the_transfer():
    out = list(feed.prefetch(iter(range(20)), depth=3, transfer=lambda x: x * 10))
    assert out == [x * 10 for x in range(20)]
    assert list(feed.prefetch(iter(range(4)), depth=0, transfer=str)) == ["0", "1", "2", "3"]


def test_prefetch_raises_the_error_where_it_happened():
    def source():
        yield 1
        yield 2
        raise KeyError("corrupt shard 7")

    got = []
    with pytest.raises(KeyError, match="corrupt shard 7"):
        for x in feed.prefetch(source(), depth=2, transfer=lambda x: x):
            got.append(x)
    assert got == [1, 2]


def test_closing_the_consumer_stops_the_thread():
    produced = []

    def endless():
        i = 0
        while True:
            produced.append(i)
            yield i
            i += 1

    before = {t.ident for t in threading.enumerate()}
    it = feed.prefetch(endless(), depth=2, transfer=lambda x: x)
    assert [next(it) for _ in range(3)] == [0, 1, 2]
    it.close()
    time.sleep(0.3)
    n = len(produced)
    time.sleep(0.3)
    assert len(produced) == n <= 3 + 2 + 2  # stopped, at most a queue ahead
    assert not [t for t in threading.enumerate()
                if t.name == "prefetch" and t.ident not in before and t.is_alive()]


def test_frame_source_resolution(train_ds):
    caches = [train_ds.frames]
    assert feed.frame_source("host", caches) == "host"
    assert feed.frame_source("auto", caches) == "host"  # the CPU: the host path
    assert feed.frame_source("device", caches) == "device"  # honoured where it fits
    with pytest.raises(feed.FeedError, match="frame source must be one of"):
        feed.frame_source("gpu", caches)


def test_device_source_refused_when_the_caches_do_not_fit(train_ds, monkeypatch):
    monkeypatch.setattr(feed, "device_memory_free", lambda device=None: 1000)
    with pytest.raises(feed.FeedError, match=r"GiB, the device has .* free: use frames=host"):
        feed.frame_source("device", [train_ds.frames])
