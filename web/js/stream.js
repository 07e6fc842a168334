// A run's live stream: a WebSocket that survives the daemon going away. When the socket closes
// before the run has ended (a restart, a network blip), it reconnects with a growing delay, and
// the new hello brings the viewer up to date.

import { decodeFrame } from "./frame.js";
import { streamUrl } from "./api.js";

const firstRetryMs = 500;
const longestRetryMs = 8000;

export class RunStream {
  // handlers: {hello(message), frame(frame), status(run), scalars(message), ended(message),
  //            connection(state: "connecting" | "open" | "retrying" | "closed", detail)}
  constructor(id, handlers, subscription) {
    this.id = id;
    this.handlers = handlers;
    this.subscription = subscription;
    this.retryMs = firstRetryMs;
    this.closed = false;
    this.ended = false;
    this.connect();
  }

  connect() {
    this.emit("connection", "connecting");
    const socket = new WebSocket(streamUrl(this.id));
    socket.binaryType = "arraybuffer";
    this.socket = socket;
    socket.onopen = () => {
      this.retryMs = firstRetryMs;
      this.emit("connection", "open");
    };
    socket.onmessage = (event) => this.receive(event.data);
    socket.onclose = () => {
      if (this.closed || this.ended) {
        this.emit("connection", "closed");
        return;
      }
      this.emit("connection", "retrying", `reconnecting in ${(this.retryMs / 1000).toFixed(1)} s`);
      this.timer = setTimeout(() => this.connect(), this.retryMs);
      this.retryMs = Math.min(2 * this.retryMs, longestRetryMs);
    };
  }

  receive(data) {
    if (typeof data !== "string") {
      this.emit("frame", decodeFrame(data));
      return;
    }
    const message = JSON.parse(data);
    if (message.type === "hello") {
      this.send({ type: "subscribe", ...this.subscription });
    } else if (message.type === "ended") {
      this.ended = true;
    }
    this.emit(message.type, message);
  }

  send(message) {
    if (this.socket?.readyState === WebSocket.OPEN) this.socket.send(JSON.stringify(message));
  }

  emit(name, ...args) {
    this.handlers[name]?.(...args);
  }

  close() {
    this.closed = true;
    clearTimeout(this.timer);
    this.socket?.close();
    this.emit("connection", "closed");
  }
}
