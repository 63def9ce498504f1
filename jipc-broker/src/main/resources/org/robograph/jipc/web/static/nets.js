// Draws a net from its XML (places, transitions, arcs at their editor positions) and updates its marking.
import {el} from './svg.js';

const cache = new Map();

// The gateway's --nets folder first; else `fallback()` (the dispatcher's Petri_Net_Definition query) gives the XML.
export function loadNet(name, fallback) {
  if (!cache.has(name)) {
    cache.set(name, fetch(`nets/${encodeURIComponent(name)}.net.xml`, {credentials: 'same-origin'})
      .then(r => r.ok ? r.text() : (fallback ? fallback() : Promise.reject(new Error(`no XML for ${name}`))))
      .then(parseNet)
      .catch(e => { cache.delete(name); throw e; }));
  }
  return cache.get(name);
}

function parseNet(text) {
  const doc = new DOMParser().parseFromString(text, 'application/xml');
  const all = (tag) => Array.from(doc.getElementsByTagNameNS('*', tag));
  const node = (e, i, kind) => ({id: e.getAttribute('id'), name: e.getAttribute('name') || e.getAttribute('id'),
    x: Number(e.getAttribute('x') ?? (60 + 80 * i)), y: Number(e.getAttribute('y') ?? (kind === 'p' ? 40 : 90)), kind});
  const places = all('place').map((e, i) => node(e, i, 'p'));
  const transitions = all('transition').map((e, i) => node(e, i, 't'));
  const arcs = all('arc').map(e => ({from: e.getAttribute('from'), to: e.getAttribute('to'),
    inhibitor: e.getAttribute('kind') === 'inhibitor'}));
  return {places, transitions, arcs};
}

export function drawNet(net, parent) {
  const nodes = new Map([...net.places, ...net.transitions].map(n => [n.id, n]));
  const xs = [...nodes.values()].map(n => n.x), ys = [...nodes.values()].map(n => n.y);
  const minX = Math.min(...xs) - 40, minY = Math.min(...ys) - 25;
  const w = Math.max(...xs) - minX + 80, h = Math.max(...ys) - minY + 30;
  const svg = el('svg', {class: 'net', viewBox: `${minX} ${minY} ${w} ${h}`}, parent);
  const defs = el('defs', {}, svg);
  const m = el('marker', {id: 'arrow', viewBox: '0 0 10 10', refX: 10, refY: 5, markerWidth: 6, markerHeight: 6,
    orient: 'auto-start-reverse'}, defs);
  el('path', {d: 'M0,0 L10,5 L0,10 z', fill: '#666'}, m);
  for (const a of net.arcs) {
    const f = nodes.get(a.from), t = nodes.get(a.to);
    if (!f || !t) continue;
    const dx = t.x - f.x, dy = t.y - f.y, len = Math.hypot(dx, dy) || 1;
    const rf = f.kind === 'p' ? 14 : 6, rt = t.kind === 'p' ? 14 : 6;
    el('line', {class: 'arc', x1: f.x + dx / len * rf, y1: f.y + dy / len * rf,
      x2: t.x - dx / len * rt, y2: t.y - dy / len * rt}, svg);
  }
  const refs = {places: new Map(), transitions: new Map()};
  for (const p of net.places) {
    const g = el('g', {'data-place': p.id}, svg);
    const c = el('circle', {class: 'place', cx: p.x, cy: p.y, r: 14}, g);
    const tok = el('circle', {class: 'token', cx: p.x, cy: p.y, r: 5, visibility: 'hidden'}, g);
    el('text', {x: p.x + 17, y: p.y + 4}, g, p.name);
    refs.places.set(p.id, {g, c, tok});
  }
  for (const t of net.transitions) {
    const g = el('g', {'data-transition': t.id}, svg);
    const r = el('rect', {class: 'transition', x: t.x - 14, y: t.y - 4, width: 28, height: 8}, g);
    el('text', {x: t.x + 17, y: t.y + 4}, g, t.name);
    refs.transitions.set(t.id, {g, r});
  }
  return refs;
}

export function showMarking(refs, marking, fired) {
  for (const [id, p] of refs.places) {
    const on = marking.has(id);
    p.c.classList.toggle('marked', on);
    p.g.setAttribute('data-marked', String(on));
    p.tok.setAttribute('visibility', on ? 'visible' : 'hidden');
  }
  for (const [id, t] of refs.transitions) {
    t.r.classList.toggle('fired', id === fired);
    t.g.setAttribute('data-fired', String(id === fired));
  }
}
