// The web monitor: login, fleet map, dispatchers with their running nets, queue and ended tasks, operator controls.
import {JipcConnection} from './jipc.js';
import {FleetMap} from './map.js';
import {loadNet, drawNet, showMarking} from './nets.js';

const $ = (id) => document.getElementById(id);
const KEY = 'robograph.monitor';
const map = new FleetMap($('map'));
const dispatchers = new Map(); // name -> {instances: Map, ended: [], seq, el}
let conn = null;
let operator = false;
let library = [];
let operatorSubs = false;

function showError(text) { $('errors').textContent = text; }

function login(name, token) {
  sessionStorage.setItem(KEY, JSON.stringify({name, token}));
  $('login-error').textContent = '';
  conn = new JipcConnection(name, token, {
    welcome: onWelcome,
    msg: onMessage,
    error: (f) => showError(`error ${f.code}: ${f.message}`),
    state: (s) => { $('conn').textContent = s === 'up' ? 'connected' : 'reconnecting…'; $('conn').className = 'conn ' + s; },
    refused: (f) => {
      sessionStorage.removeItem(KEY);
      $('main').hidden = true; $('who').hidden = true; $('login').hidden = false;
      $('login-error').textContent = `Login refused (${f.code}): ${f.message}`;
    },
  });
  conn.subscribe('robot_pose');
  conn.subscribe('Petri_Net_Status');
  conn.subscribe('End_Petri_Net');
  conn.subscribe('intrusion_alarm');
}

async function onWelcome(w) {
  const roles = w.roles || [];
  operator = w.user === '(open)' || roles.includes('operator') || roles.includes('admin');
  $('user').textContent = w.user || '?';
  $('name').textContent = w.name;
  $('role').textContent = roles.length ? roles.join(', ') : (w.user === '(open)' ? 'open broker' : 'none');
  $('login').hidden = true; $('main').hidden = false; $('who').hidden = false;
  showError('');
  if (operator && !operatorSubs) {
    operatorSubs = true;
    conn.subscribe('Petri_Net_Accepted');
    conn.subscribe('Petri_Net_Rejected');
  }
  updateControls();
  if (!map.layer) map.load();
  if (!library.length) {
    try { library = await (await fetch('nets/', {credentials: 'same-origin'})).json(); } catch (e) { library = []; }
    $('run-net').replaceChildren(...library.map(n => new Option(n, n)));
  }
  // re-sync: every dispatcher the catalog knows, from its snapshot
  try {
    const types = await conn.catalog();
    const names = new Set();
    for (const t of types) {
      if (t.type === 'Petri_Net_Snapshot' || t.type === 'Run_Petri_Net') (t.subscribers || []).forEach(n => names.add(n));
      if (t.type === 'Petri_Net_Status') (t.publishers || []).forEach(n => names.add(n));
    }
    names.delete(w.name);
    for (const d of names) syncDispatcher(d);
    if (!names.size) {
      // nobody listed: ask whoever serves snapshots; the reply names its dispatcher
      conn.query('Petri_Net_Snapshot', {}).then(s => s.dispatcher && syncDispatcher(s.dispatcher)).catch(() => {});
    }
  } catch (e) { /* a later status names the dispatcher */ }
}

function updateControls() {
  $('run').disabled = !operator;
  for (const b of document.querySelectorAll('button.cancel')) b.disabled = !operator;
  $('run-note').textContent = operator ? '' : 'viewer: starting and cancelling tasks is not permitted';
}

function dispatcher(name) {
  let d = dispatchers.get(name);
  if (!d) {
    const box = document.createElement('section');
    box.className = 'dispatcher';
    box.dataset.dispatcher = name;
    box.innerHTML = '<h3></h3><div class="queue"></div><div class="instances"></div>'
      + '<h3>Ended</h3><table class="ended"><tbody></tbody></table>';
    box.querySelector('h3').textContent = name;
    $('dispatchers').appendChild(box);
    d = {name, instances: new Map(), ended: [], seq: -1, el: box};
    dispatchers.set(name, d);
    const sel = $('run-dispatcher');
    sel.appendChild(new Option(name, name));
  }
  return d;
}

async function syncDispatcher(name) {
  const d = dispatcher(name);
  d.syncing = true;
  try {
    const s = await conn.query('Petri_Net_Snapshot', {}, name);
    d.seq = s.seq;
    const seen = new Set();
    for (const i of s.instances || []) {
      seen.add(i.id);
      const inst = instance(d, i.id, i.net);
      inst.state = i.state;
      inst.owner = i.owner;
      inst.marking = new Set(i.marking || []);
      renderInstance(d, inst);
    }
    for (const id of [...d.instances.keys()]) if (!seen.has(id)) removeInstance(d, id);
    renderQueue(d, s);
  } catch (e) {
    showError(`snapshot of ${name}: ${e.code || ''} ${e.message || e}`);
  } finally {
    d.syncing = false;
  }
}

// A net's XML from its dispatcher: its hash from the snapshot, then Petri_Net_Definition.
async function definitionOf(dispatcherName, net) {
  const s = await conn.query('Petri_Net_Snapshot', {}, dispatcherName);
  const entry = Object.entries(s.nets || {}).find(([, name]) => name === net);
  if (!entry) throw new Error(`no XML for ${net}`);
  const r = await conn.query('Petri_Net_Definition', {hash: entry[0]}, dispatcherName);
  if (!r.xml) throw new Error(r.error || `no XML for ${net}`);
  return r.xml;
}

function instance(d, id, net) {
  let i = d.instances.get(id);
  if (!i) {
    const box = document.createElement('div');
    box.className = 'instance';
    box.dataset.instance = id;
    box.innerHTML = '<div><strong class="title"></strong> <span class="state"></span> '
      + '<button type="button" class="cancel">Cancel</button></div><div class="drawing"></div>';
    box.querySelector('.title').textContent = `${net} · ${id}`;
    box.querySelector('.cancel').addEventListener('click', () => cancel(d.name, id));
    box.querySelector('.cancel').disabled = !operator;
    d.el.querySelector('.instances').appendChild(box);
    i = {id, net, state: 'running', marking: new Set(), fired: null, el: box, refs: null};
    d.instances.set(id, i);
    loadNet(net, () => definitionOf(d.name, net)).then(n => { i.refs = drawNet(n, box.querySelector('.drawing')); renderInstance(d, i); })
      .catch(e => { box.querySelector('.drawing').textContent = String(e.message || e); });
  }
  return i;
}

function renderInstance(d, i) {
  i.el.dataset.state = i.state;
  i.el.querySelector('.state').textContent = `${i.state}${i.fired ? ' · fired ' + i.fired : ''}`;
  i.el.dataset.marking = [...i.marking].join(' ');
  if (i.refs) showMarking(i.refs, i.marking, i.fired);
  robotTask(d);
}

function removeInstance(d, id) {
  const i = d.instances.get(id);
  if (i) { i.el.remove(); d.instances.delete(id); }
  robotTask(d);
}

function robotTask(d) {
  const running = [...d.instances.values()].filter(i => i.state === 'running').map(i => i.net);
  const robot = d.name.split('/')[0];
  if (robot !== d.name) map.pose(robot, map.robots.get(robot)?.pose, running.join(', '));
}

function renderQueue(d, s) {
  const by = (st) => [...d.instances.values()].filter(i => i.state === st).map(i => i.id);
  const q = d.el.querySelector('.queue');
  q.textContent = `running: ${by('running').join(', ') || '—'} · suspended: ${by('suspended').join(', ') || '—'}`
    + ` · queued: ${(s && s.queued ? s.queued : by('queued')).join(', ') || '—'}`;
}

function ended(d, st) {
  d.ended.unshift(st);
  const row = document.createElement('tr');
  row.dataset.ended = st.id;
  for (const v of [st.id, st.net, st.status || '', st.result == null ? '' : JSON.stringify(st.result), st.error || '']) {
    const td = document.createElement('td'); td.textContent = v; row.appendChild(td);
  }
  d.el.querySelector('.ended tbody').prepend(row);
}

function onMessage(m) {
  const data = m.data || {};
  switch (m.type) {
    case 'robot_pose':
      map.pose(m.from.split('/')[0], data);
      break;
    case 'intrusion_alarm':
      map.alarm(m.from, data.x, data.y);
      const li = document.createElement('li');
      li.textContent = `intruder reported by ${m.from} at (${Number(data.x).toFixed(1)}, ${Number(data.y).toFixed(1)})`;
      $('alarms').prepend(li);
      break;
    case 'Petri_Net_Status': onStatus(m.from, data); break;
    case 'Petri_Net_Accepted': $('run-note').textContent = `accepted ${data.id}`; break;
    case 'Petri_Net_Rejected': $('run-note').textContent = `rejected ${data.id}: ${data.reason}`; break;
    default: break;
  }
}

function onStatus(from, s) {
  const d = dispatcher(s.dispatcher || from);
  if (d.seq >= 0 && s.seq != null && s.seq <= d.seq) return; // already in the snapshot
  const gap = d.seq >= 0 && s.seq != null && s.seq > d.seq + 1;
  if (s.seq != null) d.seq = s.seq;
  if (gap && !d.syncing) { syncDispatcher(d.name); return; }
  if (s.kind === 'ended' || s.kind === 'dequeued') {
    removeInstance(d, s.id);
    ended(d, s);
  } else if (s.id) {
    const i = instance(d, s.id, s.net);
    if (s.kind === 'queued') i.state = 'queued';
    else if (s.kind === 'suspended') i.state = 'suspended';
    else i.state = 'running';
    if (s.marking) i.marking = new Set(s.marking);
    if (s.kind === 'fired') i.fired = s.transition;
    renderInstance(d, i);
  }
  renderQueue(d);
}

function parseArgs(text) {
  const args = {};
  for (const part of text.split(',').map(p => p.trim()).filter(Boolean)) {
    const eq = part.indexOf('=');
    if (eq < 1) throw new Error(`parameter "${part}" is not NAME=VALUE`);
    const k = part.slice(0, eq).trim(), v = part.slice(eq + 1).trim();
    args[k] = v !== '' && !isNaN(Number(v)) ? Number(v) : (v === 'true' || v === 'false' ? v === 'true' : v);
  }
  return args;
}

function run() {
  const to = $('run-dispatcher').value, net = $('run-net').value;
  let args;
  try { args = parseArgs($('run-args').value); } catch (e) { showError(e.message); return; }
  const id = `web-${Date.now().toString(36)}`;
  showError('');
  conn.publish('Run_Petri_Net', {net, id, args}, to);
  $('run-note').textContent = `requested ${net} as ${id}`;
  $('run-note').dataset.requested = id;
}

function cancel(to, id) {
  showError('');
  conn.publish('Cancel_Petri_Net', {id, reason: 'cancelled from the web monitor'}, to);
}

$('login-form').addEventListener('submit', (e) => {
  e.preventDefault();
  const name = $('login-name').value.trim(), token = $('login-token').value;
  $('login-token').value = '';
  login(name, token);
});
$('run-form').addEventListener('submit', (e) => { e.preventDefault(); run(); });
$('logout').addEventListener('click', () => {
  sessionStorage.removeItem(KEY);
  if (conn) conn.close();
  location.reload();
});

const saved = sessionStorage.getItem(KEY);
if (saved) {
  const {name, token} = JSON.parse(saved);
  login(name, token);
}
window.robograph = {dispatchers, map};
