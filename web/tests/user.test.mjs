// Unit tests of the pure logic behind the workbench's per-vehicle targets,
// display units, list sweeps, share links and exports (node --test).
import test from 'node:test';
import assert from 'node:assert/strict';
import { vehicleKeyPath, findVehicleKeyPath, targetVehicle, overridesText, parseSweepValues } from '../scenario.js';
import { display, displayOf, displayTicks, formatDisplay, fromDisplay, setDisplay, siValue, toDisplay } from '../units.js';
import { typedValue } from '../panels.js';
import { linkedSetup, shareLink } from '../session.js';
import { chartSvg, csvText, niceTicks } from '../export.js';
import { flatSummary } from '../report.js';

test('every selector of [[train.overrides]] is a target of its own entry', () => {
  const s = {};
  assert.equal(vehicleKeyPath(s, 2, 'sander.wheelsets'), 'train.overrides[0].sander.wheelsets');
  assert.equal(vehicleKeyPath(s, 'unit_vehicle:1', 'wsp.enabled'), 'train.overrides[1].wsp.enabled');
  assert.equal(vehicleKeyPath(s, 'vehicle_name:DMS', 'mass'), 'train.overrides[2].mass');
  assert.deepEqual(s.train.overrides, [{ vehicle: 2 }, { unit_vehicle: 1 }, { vehicle_name: 'DMS' }]);
  // Vehicle 1 is not "the first of every unit": each has its own entry.
  assert.equal(findVehicleKeyPath(s, 1, 'mass'), undefined);
  assert.equal(findVehicleKeyPath(s, 'unit_vehicle:1', 'mass'), 'train.overrides[1].mass');
  const vehicles = [{ name: 'DMSL' }, { name: 'DMS' }, { name: 'DMSL' }, { name: 'DMS' }];
  assert.deepEqual(['all', 3, 'unit_vehicle:2', 'vehicle_name:DMS'].map((t) => targetVehicle(vehicles, t)), [0, 2, 1, 1]);
  assert.deepEqual(overridesText({ train: { overrides: [{ vehicle: 2, sander: { wheelsets: [1], rate: '2 kg/min' } }, { vehicle_name: 'DMS', mass: '40 t' }] } }),
    ['vehicle 2: sander.wheelsets, sander.rate', 'every DMS: mass']);
});

test('sweep values may be lists, written in brackets', () => {
  assert.deepEqual(parseSweepValues('[1], [1, 5]'), [[1], [1, 5]]);
  assert.deepEqual(parseSweepValues('[], [2,6], 40 mph'), [[], [2, 6], '40 mph']);
  assert.throws(() => parseSweepValues('[1, [1, 5]'), /a \[ without its \]/);
  assert.throws(() => parseSweepValues('1], [1, 5]'), /a \] without its \[/);
});

test('display units convert both ways and tick at round numbers of the unit shown', () => {
  const saved = { ...display };
  try {
    setDisplay({ speed: 'km/h', sandRate: 'kg/min', temperature: '°C', distance: 'yd', speedy: 'x' });
    assert.equal(display.speedy, undefined);
    assert.equal(toDisplay(10, 'm/s'), 36);
    assert.equal(fromDisplay(36, 'm/s'), 10);
    assert.equal(formatDisplay(1 / 30, 'kg/s'), '2 kg/min');
    // Absolute temperatures take the offset; rises and caps (differences) do not.
    assert.equal(formatDisplay(283.15, 'K', 4, false, 'environment.rail_temperature'), '10 °C');
    assert.equal(toDisplay(300, 'K', false, 'ws1.contact_temperature'), 300 - 273.15);
    assert.equal(formatDisplay(15, 'K', 4, false, 'ws1.temperature_rise'), '15 °C');
    assert.equal(formatDisplay(350, 'K', 4, false, 'train.vehicles[].wheelset.contact.thermal.cap'), '350 °C');
    assert.equal(formatDisplay(Infinity, 'm/s'), 'unlimited');
    // Lengths are yards only where they are distances travelled.
    assert.equal(displayOf('m').unit, 'm');
    assert.equal(formatDisplay(0.9144, 'm', 4, true), '1 yd');
    assert.ok(Math.abs(siValue('90 mph', 'm/s') - 40.2336) < 1e-12);
    assert.equal(siValue('36 km/h', 'm/s'), 10);
    assert.equal(siValue(12, 'm/s'), 12);
    assert.ok(Number.isNaN(siValue('notch 3', 'm/s')));
    // 0–40 m/s is 0–144 km/h: ticks at 0, 20, …, 140 km/h.
    const ticks = displayTicks(0, 40, 8, 'm/s');
    assert.deepEqual(ticks.map((t) => Math.round(toDisplay(t, 'm/s') * 1e9) / 1e9), [0, 20, 40, 60, 80, 100, 120, 140]);
    // A bare number typed is in the unit shown; "unlimited" is the default.
    const rate = { key: 'train.vehicles[].sander.rate', kind: 'quantity', unit: 'kg/s', default: '0.0333' };
    assert.equal(typedValue(rate, '3'), '3 kg/min');
    assert.equal(typedValue(rate, '0.05 kg/s'), '0.05 kg/s');
    const limit = { key: 'train.vehicles[].sander.max_speed', kind: 'quantity', unit: 'm/s', default: 'inf' };
    assert.equal(typedValue(limit, 'unlimited'), undefined);
    assert.equal(typedValue(limit, '50'), '50 km/h');
  } finally {
    setDisplay(saved);
  }
  assert.equal(typedValue({ kind: 'quantity', unit: 'm/s' }, '50'), 50);
});

test('a share link holds the set-up and reads back; a damaged one says so', () => {
  const setup = { scenario: { train: { preset: 'class158-tare' }, name: 'Sanders — wet 0.06 μ' }, layout: [{ x: 'time', series: [] }], units: { speed: 'mph' } };
  const link = shareLink({ origin: 'http://127.0.0.1:8080', pathname: '/' }, setup);
  assert.match(link, /^http:\/\/127\.0\.0\.1:8080\/#setup=[A-Za-z0-9_-]+$/);
  assert.deepEqual(linkedSetup(new URL(link).hash), setup);
  assert.equal(linkedSetup(''), undefined);
  assert.ok(linkedSetup('#setup=AAAA') instanceof Error);
});

test('CSV quotes what needs it; SVG figures hold one line per series', () => {
  assert.equal(csvText([['a', 'b, c'], ['say "hi"', 1.5]]), 'a,"b, c"\r\n"say ""hi""",1.5\r\n');
  assert.deepEqual(niceTicks(0, 1, 5), [0, 0.2, 0.4, 0.6, 0.8, 1]);
  const svg = chartSvg({ title: 'speed <m/s>', xLabel: 'time [s]', yLabel: 'm/s',
    series: [{ label: 'a', colour: 'red', x: [0, 1, 2], y: [3, 2, 1] }, { label: 'b', colour: 'blue', x: [0, 1, 2], y: [1, null, 3] }] });
  assert.equal((svg.match(/<polyline /g) ?? []).length, 3);  // b has a gap
  assert.match(svg, /speed &lt;m\/s&gt;/);
  assert.deepEqual(flatSummary({ a: 1, w: [{ x: 2 }, { x: 3 }] }), [['a', 1], ['w.1.x', 2], ['w.2.x', 3]]);
});
