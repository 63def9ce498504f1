// JIPC over WebSocket: one JSON op per text frame (JIPC.md). Reconnects with back-off and jitter.
export class JipcConnection {
  constructor(name, token, handlers) {
    this.name = name;
    this.token = token;
    this.h = handlers; // {welcome, msg, error, state, refused}
    this.subs = [];
    this.pending = new Map();
    this.next = 1;
    this.delay = 250;
    this.stopped = false;
    this.ws = null;
    this.open();
  }

  open() {
    const scheme = location.protocol === 'https:' ? 'wss' : 'ws';
    const ws = new WebSocket(`${scheme}://${location.host}/ws`);
    this.ws = ws;
    this.welcomed = false;
    ws.onopen = () => ws.send(JSON.stringify({op: 'hello', v: 1, name: this.name, token: this.token}));
    ws.onmessage = (e) => this.receive(JSON.parse(e.data));
    ws.onclose = () => this.closed();
    ws.onerror = () => {};
  }

  receive(f) {
    switch (f.op) {
      case 'welcome':
        this.welcomed = true;
        this.delay = 250;
        clearInterval(this.pinger);
        this.pinger = setInterval(() => this.send({op: 'ping', t: Date.now()}),
          Math.max(1000, (f.idleTimeoutMs || 60000) / 3));
        for (const s of this.subs) this.send(s);
        this.h.state('up');
        this.h.welcome(f);
        break;
      case 'msg': this.h.msg(f); break;
      case 'catalog': {
        const p = this.pending.get(String(f.qid));
        if (p) { this.pending.delete(String(f.qid)); p.resolve(f.types); }
        break;
      }
      case 'reply': {
        const p = this.pending.get(String(f.qid));
        if (p) { this.pending.delete(String(f.qid)); p.resolve(f.data); }
        break;
      }
      case 'error': {
        const ref = f.ref == null ? null : String(f.ref);
        const p = ref && this.pending.get(ref);
        if (p) { this.pending.delete(ref); p.reject(f); }
        if (!this.welcomed && (f.code === 'unauthorized' || f.code === 'name_in_use' || f.code === 'unsupported_version')) {
          this.stopped = true;
          this.h.refused(f);
        } else if (!p || f.code !== 'no_receiver') {
          this.h.error(f);
        }
        break;
      }
      default: break;
    }
  }

  closed() {
    clearInterval(this.pinger);
    for (const p of this.pending.values()) p.reject({code: 'disconnected', message: 'connection lost'});
    this.pending.clear();
    if (this.stopped) return;
    this.h.state('down');
    const wait = this.delay * (0.5 + Math.random());
    this.delay = Math.min(5000, this.delay * 2);
    this.timer = setTimeout(() => this.open(), wait);
  }

  send(f) {
    if (this.ws && this.ws.readyState === WebSocket.OPEN) this.ws.send(JSON.stringify(f));
  }

  subscribe(type, from) {
    const s = {op: 'sub', sid: 's' + this.next++, type};
    if (from) s.from = from;
    this.subs.push(s);
    if (this.welcomed) this.send(s);
  }

  request(frame, timeoutMs = 5000) {
    const qid = 'q' + this.next++;
    return new Promise((resolve, reject) => {
      this.pending.set(qid, {resolve, reject});
      this.send({...frame, qid});
      setTimeout(() => {
        if (this.pending.delete(qid)) reject({code: 'timeout', message: 'no answer'});
      }, timeoutMs);
    });
  }

  query(type, data, to) { return this.request({op: 'query', type, data, ...(to ? {to} : {})}); }

  catalog() { return this.request({op: 'catalog'}); }

  publish(type, data, to) {
    const mid = 'm' + this.next++;
    this.send({op: 'pub', type, data, mid, ack: true, ...(to ? {to} : {})});
    return mid;
  }

  close() {
    this.stopped = true;
    clearTimeout(this.timer);
    clearInterval(this.pinger);
    if (this.ws) this.ws.close();
  }
}
