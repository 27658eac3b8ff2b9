#include "allgrasp/io/ViewerPage.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

namespace {

// The page around the script; @TITLE@, @RESULT@ and @THREE@ are filled in.
constexpr const char* kPageHead = R"page(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>@TITLE@</title>
<style>
  body { margin: 0; font: 13px sans-serif; display: flex; height: 100vh; background: #fff; }
  #side { width: 300px; padding: 8px; box-sizing: border-box; overflow: auto; border-right: 1px solid #ddd; }
  #main { flex: 1; display: flex; flex-direction: column; min-width: 0; }
  #view { flex: 1; min-height: 0; }
  #plot { height: 220px; width: 100%; border-top: 1px solid #ddd; }
  #items { width: 100%; }
  #info { white-space: pre-wrap; font-family: monospace; font-size: 12px; }
  #position { width: 100%; }
</style>
</head>
<body>
<div id="side">
  <div id="status">loading</div>
  <p><label>show <select id="items"></select></label></p>
  <div id="controls" style="display:none">
    <input type="range" id="position" min="0" max="1000" value="0">
    <button id="previous">&lt;</button>
    <button id="next">&gt;</button>
    <button id="play">play</button>
  </div>
  <div id="info"></div>
</div>
<div id="main">
  <div id="view"></div>
  <svg id="plot" xmlns="http://www.w3.org/2000/svg"></svg>
</div>
<script type="application/json" id="allgrasp-result">@RESULT@</script>
<script>@THREE@</script>
<script>
)page";

// The viewer itself. Forward kinematics follows finger_frames() (GraspFormulation.cpp).
constexpr const char* kPageScript = R"page((function () {
  'use strict';
  const R = JSON.parse(document.getElementById('allgrasp-result').textContent);
  const status = document.getElementById('status');
  const angleUnit = R.units && R.units.angle === 'deg' ? Math.PI / 180 : 1;
  const fingers = {};
  R.hand.fingers.forEach(function (f) { fingers[f.name] = f; });
  const contactFingers = R.contacts.map(function (c) { return c.finger; });
  const v3 = function (a) { return new THREE.Vector3(a[0], a[1], a[2]); };

  const isNumber = function (x) { return typeof x === 'number' && isFinite(x); };
  const figure = function (x) { return isNumber(x) ? x.toPrecision(6) : 'none'; };

  // What can be shown: every traced curve (a path of configurations), the best configuration
  // (grasp --best) and the samples spread over the set (grasp --samples), then every solution
  // box.
  const items = [];
  (R.components || []).forEach(function (c, i) {
    if (c.path && c.path.length)
      items.push({id: 'curve' + i, label: 'curve ' + i + ' (' + c.path.length + ' points' +
                  (c.closed ? ', closed' : '') + ')', frames: c.path, component: c});
  });
  const best = R.best;
  if (best && best.found)
    items.push({id: 'best', label: 'best (' + best.objective + ', value ' + figure(best.value) +
                ', bound ' + figure(best.bound) + ', ' +
                (best.certified ? 'certified' : 'not certified') + ')', frames: [best],
                best: best});
  if (R.samples && R.samples.length)
    items.push({id: 'samples', label: 'samples (' + R.samples.length + ')', frames: R.samples,
                samples: true});
  R.solutions.forEach(function (s, i) {
    items.push({id: 'solution' + i, label: 'solution ' + i + (s.certified ? ' (certified)' : ''),
                frames: [s], solution: s});
  });

  // The page state can be set from the URL (?item=curve0&pos=0.5, or the same after '#'), so
  // that a headless browser can take pictures of given positions.
  const params = new URLSearchParams(location.search.slice(1) + '&' + location.hash.slice(1));

  // Forward kinematics as the library's finger_contact(): the product of exponentials, each
  // joint turning what follows it about its zero-configuration axis line. The points are the
  // joints' points and, last, the contact point; coincident ones are one point.
  function fingerPoints(f, angles) {
    const points = f.joints.map(function (j) { return v3(j.point); });
    points.push(v3(f.tip_point));
    for (let i = f.joints.length - 1; i >= 0; --i) {
      const o = v3(f.joints[i].point), u = v3(f.joints[i].axis).normalize();
      const a = angles[i] * angleUnit;
      for (let k = i + 1; k < points.length; ++k)
        points[k] = points[k].sub(o).applyAxisAngle(u, a).add(o);
    }
    return points.filter(function (p, k) { return k === 0 || p.distanceTo(points[k - 1]) > 0; });
  }
  function fingerBase(f) { return v3(f.joints[0].point); }
  // The collision links' names (CollisionScene): a link is named by the last joint at its
  // start, as fingerPoints() keeps one of coincident points.
  function linkNames(f) {
    const names = [];
    f.joints.forEach(function (j, i) {
      const next = i + 1 < f.joints.length ? f.joints[i + 1].point : f.tip_point;
      if (i + 1 === f.joints.length || v3(next).distanceTo(v3(j.point)) > 0) names.push(j.name);
    });
    return names;
  }
  const isPoint = function (a) { return Array.isArray(a) && a.length === 3 && a.every(isNumber); };

  function poseMatrix(T) {
    const m = new THREE.Matrix4();
    m.set(T[0][0], T[0][1], T[0][2], T[0][3], T[1][0], T[1][1], T[1][2], T[1][3],
          T[2][0], T[2][1], T[2][2], T[2][3], T[3][0], T[3][1], T[3][2], T[3][3]);
    return m;
  }

  // The size of things: a fraction of the hand's typical phalanx.
  let phalanx = 0;
  R.hand.fingers.forEach(function (f) {
    const p = fingerPoints(f, f.joints.map(function () { return 0; }));
    let length = 0;
    for (let k = 1; k < p.length; ++k) length += p[k].distanceTo(p[k - 1]);
    phalanx += length / Math.max(1, p.length - 1);
  });
  phalanx = phalanx / Math.max(1, R.hand.fingers.length) || 1;
  const radius = 0.12 * phalanx;

  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  } catch (e) {
    status.textContent = 'This browser cannot draw WebGL: ' + e.message;
    return;
  }
  const view = document.getElementById('view');
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xffffff, 1);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.45));
  const sun = new THREE.DirectionalLight(0xffffff, 0.75);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, phalanx * 0.01, phalanx * 1000);
  const hand = new THREE.Group();
  scene.add(hand);

  const unitCylinder = new THREE.CylinderBufferGeometry(1, 1, 1, 20);
  const unitSphere = new THREE.SphereBufferGeometry(1, 20, 14);
  const palmMaterial = new THREE.MeshPhongMaterial({color: 0x8a8f98});
  const contactMaterial = new THREE.MeshPhongMaterial({color: 0xd62728});
  const collisionMaterial = new THREE.MeshPhongMaterial({color: 0xff2020});
  const solidMaterial = new THREE.MeshPhongMaterial({color: 0x9fb4c8, transparent: true,
                                                     opacity: 0.45});
  const fingerMaterials = R.hand.fingers.map(function (f, i) {
    return new THREE.MeshPhongMaterial({color: new THREE.Color().setHSL(
        0.58 + 0.5 * i / Math.max(1, R.hand.fingers.length), 0.55, 0.5)});
  });
  const up = new THREE.Vector3(0, 1, 0);

  function sphere(at, r, material) {
    const m = new THREE.Mesh(unitSphere, material);
    m.position.copy(at);
    m.scale.setScalar(r);
    hand.add(m);
  }
  function capsule(a, b, r, material) {
    const d = b.clone().sub(a);
    const length = d.length();
    if (length > 0) {
      const m = new THREE.Mesh(unitCylinder, material);
      m.position.copy(a).addScaledVector(d, 0.5);
      m.quaternion.setFromUnitVectors(up, d.clone().normalize());
      m.scale.set(r, length, r);
      hand.add(m);
    }
    sphere(a, r, material);
    sphere(b, r, material);
  }

  // The palm: a slab under the finger bases and the palm origin.
  function drawPalm() {
    const box = new THREE.Box3();
    box.expandByPoint(new THREE.Vector3(0, 0, 0));
    R.hand.fingers.forEach(function (f) { box.expandByPoint(fingerBase(f)); });
    const size = box.getSize(new THREE.Vector3());
    const thin = 0.25 * phalanx;
    const m = new THREE.Mesh(new THREE.BoxBufferGeometry(1, 1, 1), palmMaterial);
    m.scale.set(Math.max(size.x, thin), Math.max(size.y, thin), Math.max(size.z, thin));
    box.getCenter(m.position);
    hand.add(m);
    R.hand.fingers.forEach(function (f) { sphere(fingerBase(f), 1.2 * radius, palmMaterial); });
  }

  function clearHand() {
    while (hand.children.length) {
      const c = hand.children.pop();
      if (c.geometry && c.geometry !== unitCylinder && c.geometry !== unitSphere &&
          !(c instanceof THREE.ArrowHelper))
        c.geometry.dispose();
    }
  }

  // Every point of a configuration (hand and contacts), for framing the camera.
  function framePoints(frame) {
    const points = [new THREE.Vector3(0, 0, 0)];
    contactFingers.forEach(function (name) {
      if (fingers[name] && frame.joints[name])
        Array.prototype.push.apply(points, fingerPoints(fingers[name], frame.joints[name]));
    });
    R.hand.fingers.forEach(function (f) { points.push(fingerBase(f)); });
    const M = poseMatrix(frame.object_pose);
    R.contacts.forEach(function (c) { points.push(v3(c.point).applyMatrix4(M)); });
    return points;
  }

  // A collision solid of the result (`grasp --collisions`): sphere, capsule or box, placed by
  // the matrix M (its body's frame), see-through.
  function drawSolid(solid, M, material) {
    if (!solid || typeof solid !== 'object') return;
    if (solid.shape === 'box' && isPoint(solid.center) && isPoint(solid.size)) {
      const m = new THREE.Mesh(new THREE.BoxBufferGeometry(solid.size[0], solid.size[1],
                                                           solid.size[2]), material);
      m.applyMatrix(new THREE.Matrix4().makeTranslation(solid.center[0], solid.center[1],
                                                        solid.center[2]).premultiply(M));
      hand.add(m);
    } else if (solid.shape === 'capsule' && isPoint(solid.from) && isPoint(solid.to) &&
               isNumber(solid.radius)) {
      capsule(v3(solid.from).applyMatrix4(M), v3(solid.to).applyMatrix4(M), solid.radius,
              material);
    } else if (solid.shape === 'sphere' && isPoint(solid.center) && isNumber(solid.radius)) {
      sphere(v3(solid.center).applyMatrix4(M), solid.radius, material);
    }
  }

  function drawFrame(frame) {
    clearHand();
    // The palm's solid where the result has one, else a slab under the finger bases.
    if (R.hand.palm_shape) drawSolid(R.hand.palm_shape, new THREE.Matrix4(), solidMaterial);
    else drawPalm();
    // A colliding configuration draws its closest pair in red.
    const marked = frame.collision === 'colliding' && Array.isArray(frame.closest_pair)
                       ? frame.closest_pair : [];
    contactFingers.forEach(function (name, k) {
      const f = fingers[name];
      const index = R.hand.fingers.indexOf(f);
      const p = fingerPoints(f, frame.joints[name]);
      const names = linkNames(f);
      const material = fingerMaterials[index];
      // The collision capsules' radius where the result gives it.
      const sized = isNumber(f.link_radius) && f.link_radius > 0;
      for (let k = 1; k < p.length; ++k)
        capsule(p[k - 1], p[k], sized ? f.link_radius : radius * (1 - 0.1 * Math.min(k - 1, 3)),
                marked.indexOf(names[k - 1]) >= 0 ? collisionMaterial : material);
    });
    const M = poseMatrix(frame.object_pose);
    if (R.object)
      drawSolid(R.object, M, marked.indexOf('object') >= 0 ? collisionMaterial : solidMaterial);
    R.contacts.forEach(function (c) {
      const at = v3(c.point).applyMatrix4(M);
      const normal = v3(c.normal).transformDirection(M);
      sphere(at, 0.6 * radius, contactMaterial);
      hand.add(new THREE.ArrowHelper(normal, at, 1.2 * phalanx, 0xd62728, 0.3 * phalanx,
                                     0.15 * phalanx));
    });
    const axes = new THREE.AxesHelper(0.8 * phalanx);
    axes.applyMatrix(M);
    hand.add(axes);
  }

  // A camera orbiting the centre of the current item; drag to turn, wheel to zoom.
  const orbit = {azimuth: 0.9, elevation: 0.5, distance: 1, centre: new THREE.Vector3()};
  function placeCamera() {
    const e = orbit.elevation, a = orbit.azimuth;
    camera.position.set(Math.cos(e) * Math.cos(a), Math.cos(e) * Math.sin(a), Math.sin(e))
        .multiplyScalar(orbit.distance).add(orbit.centre);
    camera.up.set(0, 0, 1);
    camera.lookAt(orbit.centre);
    sun.position.copy(camera.position).add(new THREE.Vector3(0, 0, orbit.distance));
  }
  function frameCamera(item) {
    const box = new THREE.Box3();
    const stride = Math.max(1, Math.floor(item.frames.length / 100));
    for (let k = 0; k < item.frames.length; k += stride)
      framePoints(item.frames[k]).forEach(function (p) { box.expandByPoint(p); });
    const sphereBound = box.getBoundingSphere(new THREE.Sphere());
    orbit.centre.copy(sphereBound.center);
    // Far enough that the bounding sphere fits the narrower of the two fields of view.
    const half = Math.min(camera.fov, camera.fov * camera.aspect) * Math.PI / 360;
    orbit.distance = 1.05 * (sphereBound.radius + 0.5 * phalanx) / Math.sin(half);
    placeCamera();
  }
  let drag = null;
  renderer.domElement.addEventListener('pointerdown', function (e) { drag = [e.clientX, e.clientY]; });
  window.addEventListener('pointerup', function () { drag = null; });
  window.addEventListener('pointermove', function (e) {
    if (!drag) return;
    orbit.azimuth -= 0.01 * (e.clientX - drag[0]);
    orbit.elevation = Math.max(-1.5, Math.min(1.5, orbit.elevation + 0.01 * (e.clientY - drag[1])));
    drag = [e.clientX, e.clientY];
    placeCamera();
    render();
  });
  renderer.domElement.addEventListener('wheel', function (e) {
    e.preventDefault();
    orbit.distance *= Math.exp(0.001 * e.deltaY);
    placeCamera();
    render();
  }, {passive: false});

  function resize() {
    const w = view.clientWidth || 400, h = view.clientHeight || 300;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  function render() { renderer.render(scene, camera); }

  // The joint angles along a path, in degrees, with the current position and the points at
  // a joint limit (shaded where past one).
  const plot = document.getElementById('plot');
  function drawPlot(item, index) {
    const ns = 'http://www.w3.org/2000/svg';
    while (plot.firstChild) plot.removeChild(plot.firstChild);
    if (item.frames.length < 2) { plot.style.display = 'none'; return; }
    plot.style.display = '';
    const W = 600, H = 220, left = 40, right = 10, top = 16, bottom = 22;
    plot.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
    const degrees = angleUnit * 180 / Math.PI;
    let lo = Infinity, hi = -Infinity;
    item.frames.forEach(function (f) {
      contactFingers.forEach(function (n) {
        f.joints[n].forEach(function (a) { lo = Math.min(lo, a * degrees); hi = Math.max(hi, a * degrees); });
      });
    });
    if (!(hi > lo)) { hi = lo + 1; lo -= 1; }
    const last = item.frames.length - 1;
    const x = function (k) { return left + (W - left - right) * k / last; };
    const y = function (a) { return top + (H - top - bottom) * (1 - (a - lo) / (hi - lo)); };
    function add(tag, attributes, text) {
      const e = document.createElementNS(ns, tag);
      for (const k in attributes) e.setAttribute(k, attributes[k]);
      if (text !== undefined) e.textContent = text;
      plot.appendChild(e);
      return e;
    }
    add('text', {x: left, y: 12, 'font-size': 11},
        item.samples ? 'joint angles (deg) by sample' : 'joint angles (deg) along the path');
    add('text', {x: 2, y: y(hi) + 4, 'font-size': 10}, hi.toFixed(0));
    add('text', {x: 2, y: y(lo), 'font-size': 10}, lo.toFixed(0));
    add('line', {x1: left, y1: y(lo), x2: W - right, y2: y(lo), stroke: '#999'});
    // Shaded: the points past a limit, where the hand cannot follow the path.
    item.frames.forEach(function (f, k) {
      if (f.within_limits !== false) return;
      const x0 = x(Math.max(0, k - 0.5)), x1 = x(Math.min(last, k + 0.5));
      add('rect', {x: x0, y: top, width: x1 - x0, height: H - top - bottom, fill: '#f8d0d0'});
    });
    // Marked along the top: the points where the configuration collides.
    item.frames.forEach(function (f, k) {
      if (f.collision !== 'colliding') return;
      const x0 = x(Math.max(0, k - 0.5)), x1 = x(Math.min(last, k + 0.5));
      add('rect', {x: x0, y: top - 6, width: x1 - x0, height: 5, fill: '#ff2020'});
    });
    contactFingers.forEach(function (n) {
      const colour = '#' + fingerMaterials[R.hand.fingers.indexOf(fingers[n])].color.getHexString();
      for (let q = 0; q < item.frames[0].joints[n].length; ++q) {
        // Samples are not in any order along the set: a mark each, no line between them.
        if (item.samples) {
          item.frames.forEach(function (f, k) {
            add('circle', {cx: x(k), cy: y(f.joints[n][q] * degrees), r: 2.5, fill: colour})
                .appendChild(document.createElementNS(ns, 'title')).textContent =
                n + ' phi' + (q + 1);
          });
          continue;
        }
        const points = item.frames.map(function (f, k) {
          return x(k).toFixed(1) + ',' + y(f.joints[n][q] * degrees).toFixed(1);
        }).join(' ');
        add('polyline', {points: points, fill: 'none', stroke: colour, 'stroke-width': 1.5,
                         'stroke-dasharray': ['', '6 2', '2 2', '8 2 2 2'][q % 4]},
            undefined).appendChild(document.createElementNS(ns, 'title')).textContent =
            n + ' phi' + (q + 1);
      }
    });
    item.frames.forEach(function (f, k) {
      (f.at_limit || []).forEach(function (l) {
        add('circle', {cx: x(k), cy: y(f.joints[l.finger][l.joint - 1] * degrees), r: 3,
                       fill: '#d62728'});
      });
    });
    add('line', {x1: x(index), y1: top, x2: x(index), y2: H - bottom, stroke: '#000',
                 'stroke-width': 1});
  }

  const list = document.getElementById('items');
  const slider = document.getElementById('position');
  const play = document.getElementById('play');
  const info = document.getElementById('info');
  const controls = document.getElementById('controls');
  let current = null;

  function show(position) {
    const last = current.frames.length - 1;
    const index = Math.max(0, Math.min(last, Math.round(position * last)));
    const frame = current.frames[index];
    drawFrame(frame);
    drawPlot(current, index);
    let text = current.label + (last > 0 ? (current.samples ? ', sample ' : ', point ') + index +
                                            ' of ' + (last + 1) : '');
    if (current.samples)
      text += '\ncomponent ' + frame.component + ', residual ' +
              figure(frame.residual && frame.residual.equations);
    if (current.best) {
      const b = current.best;
      text += '\nobjective ' + b.objective + (b.sense ? ' (' + b.sense +
              (b.unit ? ', ' + b.unit : '') + ')' : '') + '\nvalue ' + figure(b.value) +
              ', bound ' + figure(b.bound) + ', gap ' + figure(b.gap) +
              (isNumber(b.tolerance) ? ' (tolerance ' + b.tolerance + ')' : '') + '\n' +
              (b.certified ? 'certified' : 'not certified') +
              (b.complete ? ', complete' : ', not complete') +
              (b.residual && isNumber(b.residual.equations)
                   ? ', residual ' + figure(b.residual.equations) : '');
    }
    contactFingers.forEach(function (n) {
      text += '\n' + n + ': ' + frame.joints[n].map(function (a) {
        return (a * angleUnit * 180 / Math.PI).toFixed(1);
      }).join(', ') + ' deg';
    });
    // How far each fingertip is from its contact: zero on a solution, whatever the units.
    const M = poseMatrix(frame.object_pose);
    let gap = 0;
    R.contacts.forEach(function (c) {
      const p = fingerPoints(fingers[c.finger], frame.joints[c.finger]);
      const tip = p[p.length - 1];
      gap = Math.max(gap, tip.distanceTo(v3(c.point).applyMatrix4(M)));
    });
    text += '\nlargest fingertip-contact gap: ' + gap.toPrecision(6) +
            (R.units && R.units.length ? ' ' + R.units.length : '');
    if (frame.at_limit && frame.at_limit.length)
      text += '\nat a limit: ' + frame.at_limit.map(function (l) {
        return l.finger + ' phi' + l.joint + ' ' + l.side;
      }).join(', ');
    if (frame.within_limits === false)
      text += '\npast a limit: the hand cannot follow the path here';
    if (typeof frame.collision === 'string') {
      text += '\ncollision: ' + frame.collision;
      if (Array.isArray(frame.closest_pair) && isNumber(frame.clearance))
        text += ' (closest: ' + frame.closest_pair.join(' and ') + ', ' +
                frame.clearance.toPrecision(4) + (R.units && R.units.length ? ' ' + R.units.length : '') + ')';
      if (typeof frame.box_collision === 'string') text += ', over its box: ' + frame.box_collision;
    }
    if (current.component && current.component.branch_points &&
        current.component.branch_points.indexOf(index) >= 0)
      text += '\nbranch point';
    info.textContent = text;
    render();
  }

  function select(item, position) {
    current = item;
    list.value = item.id;
    controls.style.display = item.frames.length > 1 ? '' : 'none';
    slider.value = Math.round(1000 * position);
    frameCamera(item);
    show(position);
  }

  items.forEach(function (item) {
    const o = document.createElement('option');
    o.value = item.id;
    o.textContent = item.label;
    list.appendChild(o);
  });
  list.addEventListener('change', function () {
    select(items.find(function (i) { return i.id === list.value; }), 0);
  });
  slider.addEventListener('input', function () { show(slider.value / 1000); });
  // One point (or sample) back or on.
  function stepBy(offset) {
    const last = current.frames.length - 1;
    if (last < 1) return;
    const index = Math.max(0, Math.min(last, Math.round(slider.value / 1000 * last) + offset));
    slider.value = Math.round(1000 * index / last);
    show(index / last);
  }
  document.getElementById('previous').addEventListener('click', function () { stepBy(-1); });
  document.getElementById('next').addEventListener('click', function () { stepBy(1); });
  let playing = false, lastTime = 0;
  function step(time) {
    if (!playing) return;
    const dt = lastTime ? (time - lastTime) / 1000 : 0;
    lastTime = time;
    let p = slider.value / 1000 + dt / 10;
    if (p > 1) p -= 1;
    slider.value = Math.round(1000 * p);
    show(p);
    requestAnimationFrame(step);
  }
  play.addEventListener('click', function () {
    playing = !playing;
    play.textContent = playing ? 'pause' : 'play';
    lastTime = 0;
    if (playing) requestAnimationFrame(step);
  });
  window.addEventListener('resize', function () { resize(); render(); });

  resize();
  if (!items.length) {
    status.textContent = 'The result has no solution to show.';
    return;
  }
  const wanted = items.find(function (i) { return i.id === params.get('item'); }) || items[0];
  // ?index=K opens at the K-th point (or sample) of the item, ?pos=P at a fraction of it.
  const last = wanted.frames.length - 1;
  const index = parseInt(params.get('index'), 10);
  const position = index >= 0 && last > 0 ? Math.min(1, index / last)
                                          : Math.max(0, Math.min(1, parseFloat(params.get('pos')) || 0));
  select(wanted, position);
  status.textContent = R.status + ', dimension ' + R.dimension + ', ' + R.solutions.length +
                       ' solution boxes, ' + (R.components || []).length + ' components' +
                       (best && !best.found ? ', best ' + best.objective + ': ' +
                        (best.complete ? 'no configuration' : 'none found') : '');
  document.title = document.title + ' (ready)';
})();
)page";

constexpr const char* kPageTail = R"page(</script>
</body>
</html>
)page";

std::string field_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  const nlohmann::json& member(const nlohmann::json& object, const std::string& parent,
                               const std::string& key) const {
    if (!object.is_object()) fail(parent, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(field_path(parent, key), "missing");
    return *it;
  }
  const nlohmann::json& array(const nlohmann::json& object, const std::string& parent,
                              const std::string& key) const {
    const nlohmann::json& a = member(object, parent, key);
    if (!a.is_array()) fail(field_path(parent, key), "expected an array");
    return a;
  }
  void numbers(const nlohmann::json& object, const std::string& parent, const std::string& key,
               std::size_t count) const {
    const nlohmann::json& a = member(object, parent, key);
    const std::string where = field_path(parent, key);
    if (!a.is_array() || a.size() != count)
      fail(where, "expected " + std::to_string(count) + " numbers");
    for (const auto& x : a)
      if (!x.is_number()) fail(where, "expected " + std::to_string(count) + " numbers");
  }
  // A member of one JSON type: `is` (e.g. &json::is_string) tells, `expected` names the type.
  void typed(const nlohmann::json& object, const std::string& parent, const std::string& key,
             bool (nlohmann::json::*is)() const noexcept, const std::string& expected) const {
    if (!(member(object, parent, key).*is)()) fail(field_path(parent, key), "expected " + expected);
  }
  void string(const nlohmann::json& o, const std::string& parent, const std::string& key) const {
    typed(o, parent, key, &nlohmann::json::is_string, "a string");
  }
  void number(const nlohmann::json& o, const std::string& parent, const std::string& key) const {
    typed(o, parent, key, &nlohmann::json::is_number, "a number");
  }
  void integer(const nlohmann::json& o, const std::string& parent, const std::string& key) const {
    typed(o, parent, key, &nlohmann::json::is_number_integer, "an integer");
  }
  void boolean(const nlohmann::json& o, const std::string& parent, const std::string& key) const {
    typed(o, parent, key, &nlohmann::json::is_boolean, "true or false");
  }
  void pose(const nlohmann::json& object, const std::string& parent) const {
    const nlohmann::json& rows = member(object, parent, "object_pose");
    const std::string where = field_path(parent, "object_pose");
    if (!rows.is_array() || rows.size() != 4) fail(where, "expected a 4x4 matrix");
    for (const auto& row : rows) {
      if (!row.is_array() || row.size() != 4) fail(where, "expected a 4x4 matrix");
      for (const auto& x : row)
        if (!x.is_number()) fail(where, "expected a 4x4 matrix of numbers");
    }
  }
  // Joints {finger: [one number per joint]} for every finger of the grasp, and the object pose.
  void configuration(const nlohmann::json& c, const std::string& where,
                     const std::vector<std::pair<std::string, std::size_t>>& grasp_fingers) const {
    const nlohmann::json& joints = member(c, where, "joints");
    for (const auto& [name, count] : grasp_fingers)
      numbers(joints, field_path(where, "joints"), name, count);
    pose(c, where);
  }
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(file_, "field '" + where + "': " + what);
  }

 private:
  std::string file_;
};

std::string indexed(const std::string& name, std::size_t k) {
  return name + "[" + std::to_string(k) + "]";
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

}  // namespace

std::string default_three_js_path() { return "/usr/share/javascript/three/three.min.js"; }

void check_viewer_input(const nlohmann::json& result, const std::string& file) {
  const Checker check(file);
  if (!result.is_object())
    check.fail("", "expected a JSON object (the output of 'allgrasp grasp')");
  const nlohmann::json& hand = check.member(result, "", "hand");
  const nlohmann::json& hand_fingers = check.array(hand, "hand", "fingers");
  std::vector<std::string> known;
  std::vector<std::size_t> joint_counts;
  for (std::size_t k = 0; k < hand_fingers.size(); ++k) {
    const std::string where = indexed("hand.fingers", k);
    const nlohmann::json& f = hand_fingers[k];
    check.string(f, where, "name");
    check.numbers(f, where, "tip_point", 3);
    const nlohmann::json& joints = check.array(f, where, "joints");
    if (joints.empty()) check.fail(field_path(where, "joints"), "a finger needs a joint");
    for (std::size_t j = 0; j < joints.size(); ++j) {
      check.numbers(joints[j], indexed(field_path(where, "joints"), j), "point", 3);
      check.numbers(joints[j], indexed(field_path(where, "joints"), j), "axis", 3);
    }
    known.push_back(f["name"].get<std::string>());
    joint_counts.push_back(joints.size());
  }
  const nlohmann::json& contacts = check.array(result, "", "contacts");
  std::vector<std::pair<std::string, std::size_t>> grasp_fingers;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const std::string where = indexed("contacts", k);
    check.string(contacts[k], where, "finger");
    check.numbers(contacts[k], where, "point", 3);
    check.numbers(contacts[k], where, "normal", 3);
    const std::string name = contacts[k]["finger"].get<std::string>();
    const auto at = std::find(known.begin(), known.end(), name);
    if (at == known.end())
      check.fail(field_path(where, "finger"), "'" + name + "' is not a finger of 'hand'");
    grasp_fingers.emplace_back(name, joint_counts[static_cast<std::size_t>(at - known.begin())]);
  }
  const nlohmann::json& solutions = check.array(result, "", "solutions");
  for (std::size_t k = 0; k < solutions.size(); ++k)
    check.configuration(solutions[k], indexed("solutions", k), grasp_fingers);
  if (result.contains("components")) {
    const nlohmann::json& components = check.array(result, "", "components");
    for (std::size_t c = 0; c < components.size(); ++c) {
      const std::string where = indexed("components", c);
      if (!components[c].contains("path")) continue;
      const nlohmann::json& path = check.array(components[c], where, "path");
      for (std::size_t p = 0; p < path.size(); ++p)
        check.configuration(path[p], indexed(field_path(where, "path"), p), grasp_fingers);
    }
  }
  // The planner's answers (grasp --best, --samples; PlannerJson.hpp), as the page shows them.
  if (result.contains("best")) {
    const nlohmann::json& best = result["best"];
    check.string(best, "best", "objective");
    check.boolean(best, "best", "found");
    check.boolean(best, "best", "certified");
    if (best.contains("bound")) check.number(best, "best", "bound");
    if (best["found"].get<bool>()) {
      check.configuration(best, "best", grasp_fingers);
      check.number(best, "best", "value");
    }
  }
  if (result.contains("samples")) {
    const nlohmann::json& samples = check.array(result, "", "samples");
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const std::string where = indexed("samples", k);
      check.configuration(samples[k], where, grasp_fingers);
      check.integer(samples[k], where, "component");
      check.number(check.member(samples[k], where, "residual"), field_path(where, "residual"),
                   "equations");
    }
  }
  if (result.contains("units")) {
    const nlohmann::json& units = result["units"];
    if (units.contains("angle") && !(units["angle"] == "deg" || units["angle"] == "rad"))
      check.fail("units.angle", "expected \"deg\" or \"rad\"");
  }
}

std::string viewer_page(const nlohmann::json& result, const std::string& three_js,
                        const std::string& title) {
  // Inside a script element only "</" (a closing tag) and "<!--" matter; JSON allows "\/".
  std::string data = result.dump();
  replace(data, "</", "<\\/");
  replace(data, "<!--", "<\\u0021--");
  std::string escaped_title;
  for (char c : title) {
    if (c == '<')
      escaped_title += "&lt;";
    else if (c == '>')
      escaped_title += "&gt;";
    else if (c == '&')
      escaped_title += "&amp;";
    else
      escaped_title += c;
  }
  std::string head = kPageHead;
  replace(head, "@TITLE@", escaped_title);
  // Filled last: neither the data nor three.js may be searched for placeholders.
  const std::size_t result_at = head.find("@RESULT@");
  const std::size_t three_at = head.find("@THREE@");
  return head.substr(0, result_at) + data + head.substr(result_at + 8, three_at - result_at - 8) +
         three_js + head.substr(three_at + 7) + kPageScript + kPageTail;
}

std::string viewer_page_from_file(const std::string& result_file,
                                  const std::string& three_js_path) {
  std::ifstream in(result_file);
  if (!in) throw InputError(result_file, "cannot read the file");
  nlohmann::json result;
  try {
    result = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // also out_of_range: a number like 1e999
    throw InputError(result_file, std::string("malformed JSON: ") + e.what());
  }
  check_viewer_input(result, result_file);
  std::ifstream three(three_js_path);
  if (!three)
    throw InputError(three_js_path,
                     "cannot read three.js (install the Debian package libjs-three, or give "
                     "--three PATH to three.min.js)");
  std::ostringstream text;
  text << three.rdbuf();
  if (text.str().find("REVISION") == std::string::npos)
    throw InputError(three_js_path, "this does not look like three.js");
  return viewer_page(result, text.str(), "allgrasp: " + result_file);
}

}  // namespace allgrasp
