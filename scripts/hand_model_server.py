#!/usr/bin/env python3
"""A hand-fed language model: an OpenAI-compatible chat server on 127.0.0.1 whose answers were
written outside it, by any model you can only reach by hand (a chat window, another agent).

It answers each chat from the answer files; a chat it has no answer for is written to the
pending folder (one JSON file per chat: its id and messages) and refused with HTTP 400, so the
run fails at once instead of waiting. Answer the pending chats, add them to an answer file and
run again, until nothing is pending; `--record` then keeps the whole exchange as a cassette.

    scripts/hand_model_server.py --port 8765 --pending out/pending --answers answers.json &
    LLMBT_LLM_URL=http://127.0.0.1:8765/v1 LLMBT_LLM_MODEL=hand \\
      build/llmbt bench --suite all --llm openai --record cassette.jsonl

An answer file is a JSON object {"<chat id>": "<the model's answer>", ...}. A chat's id is the
SHA-256 of its messages (role and content, in order), so it names the chat, not the server.
"""
import argparse, hashlib, http.server, json, os, sys


def chat_id(messages):
    text = json.dumps([[m['role'], m['content']] for m in messages], ensure_ascii=False)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def fail(message):
    print(f'hand_model_server: {message}', file=sys.stderr)
    sys.exit(2)


def load_answers(paths):
    answers = {}
    for path in paths:
        try:
            with open(path, encoding='utf-8') as f:
                loaded = json.load(f)
        except OSError as e:
            fail(f'{path}: {e.strerror}')
        except json.JSONDecodeError as e:
            fail(f'{path}:{e.lineno}: not JSON ({e.msg})')
        if not isinstance(loaded, dict) or not all(isinstance(v, str) for v in loaded.values()):
            fail(f'{path}:1: not a JSON object of answers {{"<chat id>": "<answer>"}}')
        answers.update(loaded)
    return answers


def main():
    cli = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    cli.add_argument('--port', type=int, default=8765)
    cli.add_argument('--pending', required=True, help='folder for chats with no answer yet')
    cli.add_argument('--answers', action='append', default=[], help='answer file (JSON object)')
    args = cli.parse_args()
    os.makedirs(args.pending, exist_ok=True)
    answers = load_answers(args.answers)

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_POST(self):
            length = int(self.headers.get('Content-Length', 0))
            try:
                messages = json.loads(self.rfile.read(length))['messages']
            except (ValueError, KeyError):
                return self.reply(400, {'error': {'message': 'not a chat completion request'}})
            key = chat_id(messages)
            if key in answers:
                return self.reply(200, {'choices': [{'index': 0, 'message': {
                    'role': 'assistant', 'content': answers[key]}}]})
            with open(os.path.join(args.pending, key + '.json'), 'w', encoding='utf-8') as f:
                json.dump({'id': key, 'messages': messages}, f, ensure_ascii=False, indent=1)
            self.reply(400, {'error': {'message': f'no answer yet for chat {key}'}})

        def reply(self, status, body):
            data = json.dumps(body).encode()
            self.send_response(status)
            self.send_header('Content-Type', 'application/json')
            self.send_header('Content-Length', str(len(data)))
            self.end_headers()
            self.wfile.write(data)

        def log_message(self, *_):
            pass

    try:
        server = http.server.ThreadingHTTPServer(('127.0.0.1', args.port), Handler)
    except OSError as e:
        fail(f'cannot listen on 127.0.0.1:{args.port}: {e.strerror}')
    server.serve_forever()


if __name__ == '__main__':
    main()
